#include <fourlegs/runtime/logging.hpp>

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace fourlegs::runtime {

void init_logging(const std::string& identity, const std::string& level) {
  auto logger = spdlog::stderr_logger_mt(identity);
  logger->set_pattern("%Y-%m-%d %H:%M:%S.%e [" + identity + "] %l: %v");
  logger->set_level(spdlog::level::from_str(level));
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

}  // namespace fourlegs::runtime
