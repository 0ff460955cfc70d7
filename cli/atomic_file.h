#pragma once
/// \file
/// Output files are written completely or not at all: write a temporary file beside the
/// target, flush it, then rename it over the target (rename is atomic within a directory).

#include <filesystem>
#include <string_view>

namespace dcv::cli {

/// Throws InputError naming the file if it cannot be written (bad directory, permissions).
void write_file_atomically(const std::filesystem::path& file, std::string_view contents);

}  // namespace dcv::cli
