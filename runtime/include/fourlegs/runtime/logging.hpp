#pragma once

#include <string>

namespace fourlegs::runtime {

// Every line carries the process identity, e.g. "[robot_agent/blue/2]", so the logs of a
// match can be merged and still read. Logs go to stderr; the launcher files them per process.
void init_logging(const std::string& identity, const std::string& level = "info");

}  // namespace fourlegs::runtime
