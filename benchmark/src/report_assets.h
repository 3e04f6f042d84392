// Files compiled into the dodgebench executable for `dodgebench report`: the browser bundle
// (web/, built with its own npm build), its page, and the PNG script.
#pragma once

#include <string_view>

namespace dodge::cli {

std::string_view ReportBundleJs();   // dodgebench-report.js (three.js, Plot, d3 inside)
std::string_view ReportIndexHtml();  // index.html
std::string_view ReportPlotsPy();    // plots.py (matplotlib)

}  // namespace dodge::cli
