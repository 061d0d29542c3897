#pragma once
// Writes zip archives for the loader tests with libzip: any entry name, any content, and the
// Unix mode in the external attributes (to make a symbolic link entry, for instance).
#include <sys/stat.h>
#include <zip.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lwr::master::testing {

struct ZipEntry {
  std::string name;
  std::string content;
  unsigned mode = S_IFREG | 0644;
};

inline void write_zip(const std::filesystem::path& file, const std::vector<ZipEntry>& entries) {
  int error = 0;
  zip_t* zip = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (zip == nullptr) throw std::runtime_error("zip_open failed for " + file.string());
  for (const auto& e : entries) {
    zip_source_t* source = zip_source_buffer(zip, e.content.data(), e.content.size(), 0);
    const zip_int64_t index = zip_file_add(zip, e.name.c_str(), source, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(source);
      zip_discard(zip);
      throw std::runtime_error("zip_file_add failed for " + e.name);
    }
    zip_file_set_external_attributes(zip, static_cast<zip_uint64_t>(index), 0, ZIP_OPSYS_UNIX,
                                     static_cast<zip_uint32_t>(e.mode) << 16);
  }
  if (zip_close(zip) != 0) throw std::runtime_error("zip_close failed for " + file.string());
}

/// Every file entry of an archive, with its content.
inline std::vector<ZipEntry> read_zip(const std::filesystem::path& file) {
  int error = 0;
  zip_t* zip = zip_open(file.c_str(), ZIP_RDONLY, &error);
  if (zip == nullptr) throw std::runtime_error("cannot open " + file.string());
  std::vector<ZipEntry> entries;
  const zip_int64_t n = zip_get_num_entries(zip, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    zip_stat_t stat;
    zip_stat_index(zip, static_cast<zip_uint64_t>(i), 0, &stat);
    ZipEntry entry;
    entry.name = stat.name;
    entry.content.resize(stat.size);
    zip_file_t* f = zip_fopen_index(zip, static_cast<zip_uint64_t>(i), 0);
    if (stat.size > 0) zip_fread(f, entry.content.data(), stat.size);
    zip_fclose(f);
    if (!entry.name.empty() && entry.name.back() == '/') continue;
    entries.push_back(std::move(entry));
  }
  zip_discard(zip);
  return entries;
}

}  // namespace lwr::master::testing
