// What the file-reader fuzz targets share: a check that aborts (so libFuzzer
// records the input), the input written to a scratch file for readers that
// take a path, and the rule every reader must keep on bad input: one
// exception of its own type whose message is one line naming the file.
#ifndef PASILLO_TESTS_FUZZ_FUZZ_SUPPORT_HPP
#define PASILLO_TESTS_FUZZ_FUZZ_SUPPORT_HPP

#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#define PASILLO_FUZZ_CHECK(cond)                                                           \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      std::fprintf(stderr, "fuzz check failed at %s:%d: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                        \
    }                                                                                      \
  } while (0)

namespace pasillo {
namespace fuzz {

namespace detail {
inline std::string& scratch_dir() {
  static std::string dir;
  return dir;
}
inline std::string& scratch_file() {
  static std::string file;
  return file;
}
// Removes the scratch file and folder when the fuzzer exits normally.
inline void remove_scratch() {
  ::unlink(scratch_file().c_str());
  ::rmdir(scratch_dir().c_str());
}
}  // namespace detail

/// Writes data to a scratch file named `name` in a per-process folder (removed at exit)
/// and returns its path.
inline std::string write_input(const uint8_t* data, size_t size, const char* name) {
  std::string& dir = detail::scratch_dir();
  if (dir.empty()) {
    char tmpl[] = "/tmp/pasillo_fuzz_XXXXXX";
    PASILLO_FUZZ_CHECK(::mkdtemp(tmpl) != nullptr);
    dir = tmpl;
    detail::scratch_file() = dir + "/" + name;
    std::atexit(detail::remove_scratch);
  }
  const std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  PASILLO_FUZZ_CHECK(f != nullptr);
  PASILLO_FUZZ_CHECK(size == 0 || std::fwrite(data, 1, size, f) == size);
  PASILLO_FUZZ_CHECK(std::fclose(f) == 0);
  return path;
}

/// A reader's error message: one line that names the file first.
inline void check_one_line_error(const std::string& message, const std::string& path) {
  if (message.find('\n') != std::string::npos || message.compare(0, path.size(), path) != 0) {
    std::fprintf(stderr, "bad error message: [%s]\n", message.c_str());
    std::abort();
  }
}

}  // namespace fuzz
}  // namespace pasillo

#endif  // PASILLO_TESTS_FUZZ_FUZZ_SUPPORT_HPP
