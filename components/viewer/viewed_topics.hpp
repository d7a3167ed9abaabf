// The one table of what the viewer follows: each topic descriptor with the
// LatestSamples handler its messages go to, and whether a sample of it wakes
// the live loop. ViewerNode makes its DDS readers from it, BagPlayer the
// decoders of a recording's channels, so both take the same code path.
#ifndef PASILLO_COMPONENTS_VIEWER_VIEWED_TOPICS_HPP
#define PASILLO_COMPONENTS_VIEWER_VIEWED_TOPICS_HPP

#include "components/common/dds/topics.hpp"
#include "components/viewer/latest_samples.hpp"

namespace pasillo {
namespace viewer {

/// Calls visit(Topic{}, &LatestSamples::on_x, wakes) for every topic the viewer draws.
template <class Visit>
void visit_viewed_topics(Visit&& visit) {
  // A scan or telemetry sample wakes the live loop; the others are drawn with them.
  visit(dds::ScanFilteredTopic{}, &LatestSamples::on_scan, true);
  visit(dds::NavTelemetryTopic{}, &LatestSamples::on_telemetry, true);
  visit(dds::YawCmdTopic{}, &LatestSamples::on_yaw, false);
  visit(dds::LaserStateTopic{}, &LatestSamples::on_laser_state, false);
  visit(dds::FirmwareTelemetryTopic{}, &LatestSamples::on_firmware, false);
  visit(dds::LinkStatusTopic{}, &LatestSamples::on_link, false);
  visit(dds::SimStateTopic{}, &LatestSamples::on_sim_state, false);
  visit(dds::SimWorldTopic{}, &LatestSamples::on_sim_world, false);
}

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_VIEWED_TOPICS_HPP
