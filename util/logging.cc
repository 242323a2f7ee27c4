#include "util/logging.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

namespace swarm::util {

std::string log_to_file(const std::string& path, const std::string& name) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  try {
    auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, false);
    auto err = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    err->set_level(spdlog::level::warn);
    auto logger = std::make_shared<spdlog::logger>(name, spdlog::sinks_init_list{file, err});
    logger->set_level(spdlog::level::info);
    logger->flush_on(spdlog::level::info);
    spdlog::set_default_logger(logger);
  } catch (const spdlog::spdlog_ex& e) {
    return "cannot write the log " + path + ": " + e.what();
  }
  return "";
}

}  // namespace swarm::util
