#include "replay.hpp"

#include <fourlegs/record/mcap_reader.hpp>

#include <nlohmann/json.hpp>

#include <ostream>

namespace fourlegs::launcher {

namespace {

nlohmann::json describe(const record::McapContents& contents) {
  nlohmann::json topics = nlohmann::json::object();
  for (const auto& [id, channel] : contents.channels) {
    const auto count = contents.message_counts.find(id);
    topics[channel.topic] = count == contents.message_counts.end() ? 0 : count->second;
  }
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& problem : contents.problems) {
    problems.push_back({{"offset", problem.offset}, {"record", problem.record}, {"what", problem.what}});
  }
  nlohmann::json metadata = nlohmann::json::object();
  for (const auto& record : contents.metadata) {
    nlohmann::json values = record.values;
    values.erase("config");  // the whole match config: in the file, too long for a summary
    metadata[record.name] = values;
  }
  return {{"file_bytes", contents.file_bytes},
          {"library", contents.library},
          {"messages", contents.messages},
          {"chunks", contents.chunks},
          {"topics", topics},
          {"start_s", static_cast<double>(contents.message_start_time_ns) / 1e9},
          {"end_s", static_cast<double>(contents.message_end_time_ns) / 1e9},
          {"metadata", metadata},
          {"intact", contents.intact()},
          {"problems", problems}};
}

}  // namespace

int replay(const ReplayOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.info) {
    err << "fourlegs replay: say what to do with " << options.log.string() << ": --info\n";
    return 2;
  }
  record::McapContents contents;
  try {
    contents = record::read_mcap(options.log);
  } catch (const record::McapError& e) {
    err << "fourlegs replay: " << e.what() << "\n";
    return 2;
  }
  const auto summary = describe(contents);
  if (options.json) {
    out << summary.dump() << "\n";
  } else {
    out << options.log.string() << ": " << contents.messages << " messages in " << contents.chunks << " chunks, "
        << contents.file_bytes << " bytes, game time " << summary["start_s"].get<double>() << " s to "
        << summary["end_s"].get<double>() << " s\n";
    for (const auto& [topic, count] : summary["topics"].items()) out << "  " << topic << ": " << count << "\n";
  }
  for (const auto& problem : contents.problems) err << options.log.string() << ": " << problem.to_string() << "\n";
  return contents.intact() ? 0 : 1;
}

}  // namespace fourlegs::launcher
