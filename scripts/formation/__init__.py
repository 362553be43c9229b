"""Formation authoring tools: file format, interpolation, generator rules (formations-dt/)."""
