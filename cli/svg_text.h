#pragma once
/// \file
/// Text pieces every SVG writer of the CLI shares: numbers at a fixed precision and XML
/// escaping (svg_picture, field_svg, line_plot_svg, the stats plots).

#include <cstdio>
#include <string>
#include <string_view>

namespace dcv::cli {

/// `v` with `decimals` digits after the point (SVG coordinates: no exponent, locale-free).
inline std::string fixed_number(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// `text` with &, <, > and " replaced by their entities.
inline std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

}  // namespace dcv::cli
