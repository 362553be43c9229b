ss2d_add_test(formation_test
  SOURCES
    triangulation_test.cpp
    formation_test.cpp
    reader_test.cpp
    formation_files_test.cpp
  LIBS ss2d_formation
  LABELS formation
)
# The committed formation files, checked by formation_files_test.cpp.
target_compile_definitions(formation_test PRIVATE
  SS2D_FORMATION_DIR="${PROJECT_SOURCE_DIR}/formations-dt")

# The editor (Debian's /usr/bin/python3 with numpy and matplotlib): the committed files are
# what the rules in scripts/formation/rules.py generate, and pass the editor's own checks.
if(EXISTS /usr/bin/python3)
  add_test(NAME formation_editor_generated
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/formation_editor.py
                   generate all --check --dir ${PROJECT_SOURCE_DIR}/formations-dt)
  set_tests_properties(formation_editor_generated PROPERTIES LABELS formation
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
