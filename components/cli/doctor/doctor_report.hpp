// The two outputs of `pasillo doctor`: human (sections, one line per finding,
// severity first) and JSON (participants[], endpoints[], findings[]; docs/DOCTOR.md
// has the schema), and the exit status they imply.
#ifndef PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_REPORT_HPP
#define PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_REPORT_HPP

#include <string>

#include "components/cli/doctor/doctor_model.hpp"

namespace pasillo {
namespace doctor {

/// 0 without warnings or errors, 1 with warnings, 2 with an error.
int exit_status(const Report& report);
/// The report for a person.
std::string human_text(const Report& report);
/// The report as one JSON document (with a trailing newline).
std::string json_text(const Report& report);

}  // namespace doctor
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_DOCTOR_DOCTOR_REPORT_HPP
