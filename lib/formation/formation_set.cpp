#include "formation/formation_set.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace ss2d {

std::optional<FormationSet> FormationSet::load(const std::string& dir, std::string* error) {
    namespace fs = std::filesystem;
    auto fail = [&](std::string msg) {
        if (error) *error = std::move(msg);
        return std::nullopt;
    };
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return fail(dir + ": not a directory");
    std::vector<fs::path> files;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->path().extension() == ".conf" && it->is_regular_file(ec))
            files.push_back(it->path());
    }
    if (ec) return fail(dir + ": " + ec.message());
    if (files.empty()) return fail(dir + ": no *.conf formation files");
    // Deterministic order, so the first error reported is always the same one.
    std::sort(files.begin(), files.end());

    FormationSet set;
    for (const auto& path : files) {
        std::string why;
        auto f = Formation::readFile(path.string(), &why);
        if (!f) return fail(why);
        const std::string stem = path.stem().string();
        if (f->name() != stem)
            return fail(path.string() + ": name '" + f->name() + "' differs from the file name '" +
                        stem + "'");
        set.formations_.emplace(stem, std::move(*f));
    }
    return set;
}

const Formation* FormationSet::find(const std::string& situation) const {
    const auto it = formations_.find(situation);
    return it == formations_.end() ? nullptr : &it->second;
}

std::vector<std::string> FormationSet::names() const {
    std::vector<std::string> out;
    out.reserve(formations_.size());
    for (const auto& kv : formations_) out.push_back(kv.first);
    return out;
}

}  // namespace ss2d
