// Running `pasillo doctor --format json` as a child process of a test, and reading
// its findings.
#ifndef PASILLO_TESTS_COMPONENTS_DOCTOR_DOCTOR_RUN_HPP
#define PASILLO_TESTS_COMPONENTS_DOCTOR_DOCTOR_RUN_HPP

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/kit/child_process.hpp"

namespace pasillo {
namespace doctortest {

/// What one doctor run gave.
struct DoctorRun {
  int status = -1;      ///< exit code, -1 when it did not exit
  nlohmann::json json;  ///< its report
  std::string err;      ///< its stderr
  /// The findings of this kind.
  std::vector<nlohmann::json> findings(const std::string& kind) const {
    std::vector<nlohmann::json> out;
    if (!json.is_object()) return out;
    for (const auto& f : json["findings"]) {
      if (f["kind"] == kind) out.push_back(f);
    }
    return out;
  }
  /// The finding of this kind about this subject; null when there is none.
  nlohmann::json finding(const std::string& kind, const std::string& subject) const {
    for (const auto& f : findings(kind)) {
      if (f["subject"] == subject) return f;
    }
    return nullptr;
  }
  /// The report, for failure messages.
  std::string text() const { return (json.is_null() ? std::string() : json.dump(1)) + err; }
};

/// Starts doctor; call DoctorChild::finish() for its result.
class DoctorChild {
 public:
  DoctorChild(const std::vector<std::string>& args, const std::vector<std::string>& env) {
    std::vector<std::string> argv = {PASILLO_CLI, "doctor", "--format", "json"};
    argv.insert(argv.end(), args.begin(), args.end());
    child_ = std::make_unique<kit::ChildProcess>(argv, env);
  }
  /// Waits for the exit and parses the report.
  DoctorRun finish() {
    DoctorRun run;
    const auto status = child_->wait_exit(60.0);
    if (status.has_value() && WIFEXITED(*status)) run.status = WEXITSTATUS(*status);
    run.err = child_->stderr_text();
    run.json = nlohmann::json::parse(child_->stdout_text(), nullptr, false);
    if (run.json.is_discarded()) {
      ADD_FAILURE() << "doctor's stdout is not JSON: " << child_->stdout_text() << run.err;
      run.json = nullptr;
    }
    return run;
  }

 private:
  std::unique_ptr<kit::ChildProcess> child_;
};

}  // namespace doctortest
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_DOCTOR_DOCTOR_RUN_HPP
