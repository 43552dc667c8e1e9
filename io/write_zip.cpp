#include "io/write_zip.hpp"

#include <zip.h>

#include "core/input_error.hpp"
#include "io/atomic_file.hpp"

namespace mlslice {

namespace {

// DOS date of 1980-01-01 (year − 1980 in bits 9–15, month in 5–8, day in 0–4), time 00:00.
constexpr zip_uint16_t kDosDate = (0u << 9) | (1u << 5) | 1u;
constexpr zip_uint16_t kDosTime = 0;

[[noreturn]] void fail(const std::string& path, const std::string& what, zip_error_t* error) {
  const std::string why = error ? zip_error_strerror(error) : "unknown error";
  throw InputError(path + ": cannot build the zip archive (" + what + ": " + why + ")");
}

}  // namespace

void write_zip(const std::string& path, const std::vector<ZipEntry>& entries) {
  AtomicFile file(path);  // first: an unwritable folder fails before any work
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* memory = zip_source_buffer_create(nullptr, 0, 0, &error);
  if (!memory) fail(path, "memory buffer", &error);
  zip_source_keep(memory);  // the archive's bytes are read back after zip_close
  zip_t* archive = zip_open_from_source(memory, ZIP_TRUNCATE, &error);
  if (!archive) {
    zip_source_free(memory);
    fail(path, "open", &error);
  }
  // Gives the archive and the buffer up and throws with libzip's reason.
  auto abandon = [&](const std::string& what) {
    const std::string why = zip_error_strerror(zip_get_error(archive));
    zip_discard(archive);
    zip_source_free(memory);
    throw InputError(path + ": cannot build the zip archive (" + (what.empty() ? why : what + ": " + why) + ")");
  };
  for (const ZipEntry& e : entries) {
    zip_source_t* source = zip_source_buffer(archive, e.bytes.data(), e.bytes.size(), 0);
    const zip_int64_t index = source ? zip_file_add(archive, e.name.c_str(), source, ZIP_FL_ENC_UTF_8) : -1;
    if (index < 0) {
      if (source) zip_source_free(source);
      abandon(e.name);
    }
    const auto i = static_cast<zip_uint64_t>(index);
    zip_set_file_compression(archive, i, e.deflate ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 9);
    zip_file_set_dostime(archive, i, kDosTime, kDosDate, 0);
  }
  if (zip_close(archive) != 0) abandon("");
  std::string bytes;
  if (zip_source_open(memory) == 0) {
    char buf[65536];
    for (zip_int64_t n; (n = zip_source_read(memory, buf, sizeof buf)) > 0;) bytes.append(buf, static_cast<std::size_t>(n));
    zip_source_close(memory);
  }
  zip_source_free(memory);
  if (bytes.empty()) throw InputError(path + ": cannot build the zip archive (no bytes)");
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

}  // namespace mlslice
