// The soak's figure: RSS and CPU of every process over time, two panels with
// axes, labels and a legend, written as a PNG (OpenCV).
#ifndef PASILLO_TESTS_SOAK_SOAK_PLOT_HPP
#define PASILLO_TESTS_SOAK_SOAK_PLOT_HPP

#include <map>
#include <string>
#include <vector>

#include "tests/soak/soak_judge.hpp"

namespace pasillo {
namespace soak {

/// Draws rows per process name into `png_path`; false with *error when it cannot write it.
/// warmup_s is marked on both panels.
bool write_plot(const std::string& png_path, const std::vector<std::string>& order,
                const std::map<std::string, std::vector<Row>>& rows, double warmup_s,
                const std::string& title, std::string* error);

}  // namespace soak
}  // namespace pasillo

#endif  // PASILLO_TESTS_SOAK_SOAK_PLOT_HPP
