#pragma once
// The monitor's page: deploy/monitor/web/*, compiled into the program at build time
// (web_assets.cmake), so the server needs no files at run time and nothing from the internet.

#include <span>
#include <string_view>

namespace fourlegs::monitor {

struct WebAsset {
  std::string_view path;          // "index.html", "monitor.js", ...
  std::string_view content_type;  // "text/html; charset=utf-8", ...
  std::string_view content;
};

std::span<const WebAsset> web_assets();

}  // namespace fourlegs::monitor
