#pragma once
// SHA-256 (FIPS 180-4) of a file, as lowercase hex, for the job reports.
#include <cstdint>
#include <string>

namespace mlslice {

std::string sha256_hex(const std::string& bytes);
// Throws InputError naming the file if it cannot be read.
std::string sha256_file(const std::string& path, std::uintmax_t* size = nullptr);

}  // namespace mlslice
