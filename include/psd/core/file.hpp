#pragma once
// Whole-file writes that readers never see half done, and whole-file reads.
#include <string>
#include <string_view>

namespace psd {

// Writes content to path.tmp.<pid>, fsyncs it and renames it onto path, so
// readers never see a half-written file and a kill or a failed write at any
// point leaves the previous file intact. On failure the temporary file is
// removed and OutputError "PATH: write failed: <reason>" is thrown. A
// path.tmp.<pid> left by a process that was killed while writing (its pid no
// longer runs) is removed first.
void write_file_atomic(const std::string& path, std::string_view content);

// The last step of such a write for a file that another library wrote to
// `tmp` (PLplot's figures): fsyncs tmp and renames it onto path; on failure
// removes tmp and throws OutputError naming path.
void replace_file(const std::string& tmp, const std::string& path);

// `text` (a label, a mode name) made safe as part of a file name: every
// character outside [A-Za-z0-9_-] becomes '_' (so no '/', no "..", no
// hidden file); an empty text becomes "_".
std::string safe_file_stem(const std::string& text);

// `name` inside the folder `dir`: "dir/name", or `name` itself when dir is
// empty (a bare file name is in the working folder, never at the root).
std::string path_in(const std::string& dir, const std::string& name);

// The whole content of a file; InputError "PATH:0:0: cannot read file" when it
// cannot be opened.
std::string read_file(const std::string& path);

}  // namespace psd
