// Test helpers of the pasillo-sim process tests: a temporary folder for the
// ptys and outputs, and paths of the source tree.
#ifndef PASILLO_TESTS_COMPONENTS_SIM_SIM_TEST_FILES_HPP
#define PASILLO_TESTS_COMPONENTS_SIM_SIM_TEST_FILES_HPP

#include <sys/stat.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace pasillo {
namespace simtest {

/// A fresh folder under $TMPDIR (or /tmp), removed with its files at destruction.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base != nullptr ? base : "/tmp") + "/pasillo-sim-XXXXXX";
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    if (::mkdtemp(buf.data()) != nullptr) path_ = buf.data();
  }
  ~TempDir() {
    if (!path_.empty()) (void)!std::system(("rm -rf '" + path_ + "'").c_str());
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline bool exists(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0;
}

/// Paths of the source tree's configuration.
inline std::string source_path(const std::string& relative) {
  return std::string(PASILLO_SOURCE_DIR) + "/" + relative;
}

}  // namespace simtest
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_SIM_SIM_TEST_FILES_HPP
