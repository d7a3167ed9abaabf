// The security tests' material (tests/security/make_test_material.sh, over the
// real deploy/security/make_security.sh): the genuine tree, a rogue tree (other
// CAs) and a forged tree (the genuine operator identity with permissions
// granting rt/yaw_cmd signed by the rogue permissions CA). Made under the build
// tree (PASILLO_SECURITY_MATERIAL) and never committed.
#ifndef PASILLO_TESTS_SECURITY_SECURITY_MATERIAL_HPP
#define PASILLO_TESTS_SECURITY_SECURITY_MATERIAL_HPP

#include <sys/wait.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace pasillo {
namespace sectest {

/// Folders of the three trees (each a valid PASILLO_SECURITY_DIR).
struct Material {
  std::string genuine;  ///< the deployment's material (deploy/security/permissions.table)
  std::string rogue;    ///< same identity names, other identity and permissions CAs
  std::string forged;   ///< genuine identity CA and operator identity, rogue permissions
};

/// Runs a shell command; its exit status, or -1 when it did not exit.
inline int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Makes (or checks) the three trees; throws std::runtime_error naming the log on failure.
inline Material material() {
  const std::string base = PASILLO_SECURITY_MATERIAL;
  const std::string log = base + ".log";
  const std::string command = "'" + std::string(PASILLO_SECURITY_TEST_DIR) +
                              "/make_test_material.sh' '" + base + "' >'" + log + "' 2>&1";
  if (run_shell(command) != 0) {
    throw std::runtime_error("make_test_material.sh failed, see " + log);
  }
  return Material{base + "/genuine", base + "/rogue", base + "/forged"};
}

}  // namespace sectest
}  // namespace pasillo

#endif  // PASILLO_TESTS_SECURITY_SECURITY_MATERIAL_HPP
