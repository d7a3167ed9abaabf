// Parameters at run time on the secure profile (docs/PARAMS_LIVE.md): a real
// pasillo-navigator (identity navigator) serves its parameters; the real `pasillo param`
// as `operator` (granted rt/param_request in deploy/security/permissions.table) sets
// nd.security_distance_m, while as `observer` or `laser` (not granted) it cannot even
// create its request writer: refused locally, exit 2, and the value is unchanged.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <string>
#include <vector>

#include "tests/kit/child_process.hpp"
#include "tests/security/security_material.hpp"
#include "tests/security/test_participant.hpp"

namespace pasillo {
namespace {

struct CliRun {
  int status;
  std::string out;
  std::string err;
};

CliRun param(const std::vector<std::string>& env, std::vector<std::string> args) {
  std::vector<std::string> argv = {PASILLO_CLI, "param"};
  argv.insert(argv.end(), args.begin(), args.end());
  kit::ChildProcess cli(argv, env);
  const std::optional<int> status = cli.wait_exit(60.0);
  const int code = status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
  return CliRun{code, cli.stdout_text(), cli.stderr_text()};
}

TEST(SecureParams, OnlyGrantedIdentitiesSetParameters) {
  kit::ShmGuard shm;
  const sectest::Material material = sectest::material();
  const int domain = kit::fresh_domain_id();
  const std::vector<std::string> env = sectest::secure_env(domain, material.genuine);
  kit::ChildProcess nav({PASILLO_NAVIGATOR, "--id", "nav_main"}, env);

  const CliRun set = param(env, {"set", "nav_main", "nd.security_distance_m=0.5", "--identity",
                                 "operator", "--timeout", "30"});
  EXPECT_EQ(set.status, 0) << set.out << set.err << nav.stderr_text();
  EXPECT_NE(set.out.find("nav_main: accepted"), std::string::npos) << set.out;
  for (const std::string identity : {"observer", "laser"}) {
    const CliRun denied = param(env, {"set", "nav_main", "nd.security_distance_m=0.3", "--identity",
                                      identity, "--timeout", "5"});
    EXPECT_EQ(denied.status, 2) << identity << ": " << denied.out << denied.err;
  }
  const CliRun get =
      param(env, {"get", "nav_main", "nd.security_distance_m", "--identity", "operator",
                  "--timeout", "30"});  // a bound on failure: secure discovery on a busy machine
  EXPECT_EQ(get.out, "nd.security_distance_m: 0.5\n") << get.err;
  EXPECT_EQ(nav.stderr_text().find("params_unavailable"), std::string::npos) << nav.stderr_text();
  EXPECT_EQ(nav.terminate(), 0) << nav.stderr_text();
}

}  // namespace
}  // namespace pasillo
