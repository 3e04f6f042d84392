// The files are placed in the object file by the assembler (.incbin), so the executable carries
// them without a generated C array (a megabyte of JavaScript as a C array compiles slowly).
// CMake passes the paths and makes this file depend on them.
#include "report_assets.h"

// clang-format off
#define DODGE_EMBED(name, path)                                \
  __asm__(".section .rodata\n"                                \
          ".balign 16\n"                                      \
          ".global dodge_asset_" #name "_begin\n"             \
          "dodge_asset_" #name "_begin:\n"                    \
          ".incbin \"" path "\"\n"                            \
          ".global dodge_asset_" #name "_end\n"               \
          "dodge_asset_" #name "_end:\n"                      \
          ".byte 0\n"                                         \
          ".previous\n");                                     \
  extern "C" const char dodge_asset_##name##_begin[];         \
  extern "C" const char dodge_asset_##name##_end[];
// clang-format on

DODGE_EMBED(bundle_js, DODGE_REPORT_BUNDLE_JS)
DODGE_EMBED(index_html, DODGE_REPORT_INDEX_HTML)
DODGE_EMBED(plots_py, DODGE_REPORT_PLOTS_PY)

namespace dodge::cli {

namespace {
std::string_view Span(const char* begin, const char* end) {
  return {begin, static_cast<size_t>(end - begin)};
}
}  // namespace

std::string_view ReportBundleJs() {
  return Span(dodge_asset_bundle_js_begin, dodge_asset_bundle_js_end);
}
std::string_view ReportIndexHtml() {
  return Span(dodge_asset_index_html_begin, dodge_asset_index_html_end);
}
std::string_view ReportPlotsPy() {
  return Span(dodge_asset_plots_py_begin, dodge_asset_plots_py_end);
}

}  // namespace dodge::cli
