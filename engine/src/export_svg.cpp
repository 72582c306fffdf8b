// Print and cutting-machine SVG (exports.h). Both put width/height in mm with a matching
// viewBox and no units inside, because cutter software reads bare SVG user units at 72, 90 or
// 96 per inch and would scale the card.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "export_colour.h"
#include "export_graph.h"
#include "image_codec.h"
#include "popcard/exports.h"

namespace popcard {

using detail::formatMm;

namespace {

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// Path data of a y-up drawing path in an SVG whose y runs down from the top of heightMm.
std::string pathData(const detail::LinePath& path, double heightMm) {
  std::string d;
  for (size_t i = 0; i < path.points.size(); ++i)
    d += (i == 0 ? "M" : " L") + formatMm(path.points[i].x) + " " + formatMm(heightMm - path.points[i].u);
  if (path.closed) d += " Z";
  return d;
}

std::string header(double widthMm, double heightMm, const std::string& title) {
  const std::string w = formatMm(widthMm), h = formatMm(heightMm);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" "
      "version=\"1.1\" width=\"" + w + "mm\" height=\"" + h + "mm\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  if (!title.empty()) out += "<title>" + xmlEscaped(title) + "</title>\n";
  return out;
}

std::string layerOpen(const std::string& id, const std::string& label, const std::string& attributes) {
  return "<g id=\"" + id + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" + label + "\" " + attributes + ">\n";
}

std::string rgbHex(const double rgb[3]) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", int(std::lround(rgb[0] * 255)), int(std::lround(rgb[1] * 255)),
                int(std::lround(rgb[2] * 255)));
  return buffer;
}

std::string strokeAttributes(detail::Ink ink) {
  const detail::InkStyle& style = detail::inkStyle(ink);
  std::string out = "fill=\"none\" stroke=\"" + rgbHex(style.rgb) + "\" stroke-width=\"" + formatMm(style.widthMm) +
                    "\" stroke-linecap=\"butt\" stroke-linejoin=\"round\"";
  if (!style.dashMm.empty()) {
    out += " stroke-dasharray=\"";
    for (size_t i = 0; i < style.dashMm.size(); ++i) out += (i ? " " : "") + formatMm(style.dashMm[i]);
    out += "\"";
  }
  return out;
}

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t k = 0; k < bytes.size(); k += 3) {
    const uint32_t n = uint32_t(bytes[k]) << 16 | (k + 1 < bytes.size() ? uint32_t(bytes[k + 1]) << 8 : 0) |
                       (k + 2 < bytes.size() ? uint32_t(bytes[k + 2]) : 0);
    out += digits[n >> 18 & 63];
    out += digits[n >> 12 & 63];
    out += k + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
    out += k + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

// The "colour" layer: the sheet in the background colour (unless white) and the map as a PNG,
// in a y-down SVG of heightMm whose card has plan point (0, 0) at (ox, oy) y-up.
std::string colourLayer(const ColourMap& map, const Plan& plan, double ox, double oy, double heightMm) {
  std::string out = layerOpen("colour", "colour", "stroke=\"none\"");
  const auto& bg = map.backgroundRgb;
  if (bg[0] != 255 || bg[1] != 255 || bg[2] != 255) {
    const double rgb[3] = {bg[0] / 255.0, bg[1] / 255.0, bg[2] / 255.0};
    out += "<rect x=\"" + formatMm(ox) + "\" y=\"" + formatMm(heightMm - (oy + plan.backHeightMm)) + "\" width=\"" +
           formatMm(plan.widthMm) + "\" height=\"" + formatMm(plan.backHeightMm + plan.floorDepthMm) + "\" fill=\"" +
           rgbHex(rgb) + "\"/>\n";
  }
  out += "<image x=\"" + formatMm(ox + map.originXMm) + "\" y=\"" + formatMm(heightMm - (oy + map.topUMm)) +
         "\" width=\"" + formatMm(map.columns * map.pitchMm) + "\" height=\"" + formatMm(map.rows * map.pitchMm) +
         "\" preserveAspectRatio=\"none\" href=\"data:image/png;base64," +
         base64(detail::encodePng(map.rgb.data(), map.columns, map.rows)) + "\"/>\n";
  return out + "</g>\n";
}

bool isHexColour(const std::string& colour) {
  if (colour.size() != 7 || colour[0] != '#') return false;
  for (size_t i = 1; i < 7; ++i)
    if (!std::isxdigit(static_cast<unsigned char>(colour[i]))) return false;
  return true;
}

}  // namespace

static Result<std::string> exportPrintSvgUnguarded(const Plan& plan, const PrintSvgOptions& options) {
  const Status valid = detail::validatePlanForExport(plan);
  if (!valid.isOk()) return valid;
  if (!std::isfinite(options.marginMm) || options.marginMm < 5 || options.marginMm > 50)
    return Status(ErrorCode::InvalidArgument, "marginMm " + formatMm(options.marginMm) + " is outside [5, 50]");
  if (options.colour) {
    const Status colour = detail::validateColourMap(*options.colour, plan);
    if (!colour.isOk()) return colour;
  }
  // Page 1 of the PDF, so that the sheet prints the same from either file.
  Result<detail::Sheet> sheet = detail::layoutSheet(plan, options.page, options.marginMm, options.title);
  if (!sheet.isOk()) return sheet.status();
  const double width = sheet.value().paper.widthMm, height = sheet.value().paper.heightMm;
  const detail::Drawing& drawing = sheet.value().drawing;

  std::string out = header(width, height, options.title.empty() ? "Pop-up card template" : options.title);
  if (options.colour)
    out += colourLayer(*options.colour, plan, sheet.value().cardOriginXMm, sheet.value().cardOriginYMm, height);
  const std::pair<detail::Ink, const char*> layers[] = {
      {detail::Ink::Cut, "cut"}, {detail::Ink::Mountain, "mountain"}, {detail::Ink::Valley, "valley"}, {detail::Ink::Guide, "guides"}};
  for (const auto& [ink, name] : layers) {
    out += layerOpen(name, name, strokeAttributes(ink));
    for (const detail::Stroke& s : drawing.strokes)
      if (s.ink == ink) out += "<path d=\"" + pathData(s.path, height) + "\"/>\n";
    if (ink == detail::Ink::Guide) {
      out += "<g fill=\"#000000\" stroke=\"none\" font-family=\"Helvetica, Arial, sans-serif\">\n";
      for (const detail::Label& label : drawing.labels)
        out += "<text x=\"" + formatMm(label.xMm) + "\" y=\"" + formatMm(height - label.yMm) + "\" font-size=\"" +
               formatMm(label.sizeMm) + "\"" +
               (label.ink == detail::Ink::Cut ? "" : " fill=\"" + rgbHex(detail::inkStyle(label.ink).rgb) + "\"") + ">" +
               xmlEscaped(label.text) + "</text>\n";
      out += "</g>\n";
    }
    out += "</g>\n";
  }
  return out + "</svg>\n";
}

static Result<std::string> exportCutSvgUnguarded(const Plan& plan, const CutSvgOptions& options) {
  const Status valid = detail::validatePlanForExport(plan);
  if (!valid.isOk()) return valid;
  if (!std::isfinite(options.marginMm) || options.marginMm < 0 || options.marginMm > 100)
    return Status(ErrorCode::InvalidArgument, "marginMm " + formatMm(options.marginMm) + " is outside [0, 100]");
  if (!std::isfinite(options.strokeMm) || options.strokeMm <= 0 || options.strokeMm > 1)
    return Status(ErrorCode::InvalidArgument, "strokeMm " + formatMm(options.strokeMm) + " is outside (0, 1]");
  if (!isHexColour(options.cutColor) || !isHexColour(options.scoreColor))
    return Status(ErrorCode::InvalidArgument, "cutColor and scoreColor must be \"#rrggbb\", got \"" + options.cutColor +
                                                  "\" and \"" + options.scoreColor + "\"");
  if (options.cutColor == options.scoreColor)
    return Status(ErrorCode::InvalidArgument, "cutColor and scoreColor are both " + options.cutColor +
                                                  "; a machine would cut the folds");
  const double m = options.marginMm;
  double width = plan.widthMm + 2 * m, height = plan.backHeightMm + plan.floorDepthMm + 2 * m;
  // Where plan point (0, 0) lies, y up from the bottom of the SVG.
  double ox = m, oy = m + plan.floorDepthMm;
  if (options.printPage) {
    if (!std::isfinite(options.printMarginMm) || options.printMarginMm < 5 || options.printMarginMm > 50)
      return Status(ErrorCode::InvalidArgument, "printMarginMm " + formatMm(options.printMarginMm) + " is outside [5, 50]");
    Result<detail::Sheet> sheet = detail::layoutSheet(plan, *options.printPage, options.printMarginMm, options.printTitle);
    if (!sheet.isOk()) return sheet.status();
    width = sheet.value().paper.widthMm, height = sheet.value().paper.heightMm;
    ox = sheet.value().cardOriginXMm, oy = sheet.value().cardOriginYMm;
  }
  const detail::PlanLines lines = detail::planLines(detail::buildPlanGraph(plan));
  // Plan (x, u) -> SVG (ox + x, height - (oy + u)).
  auto paths = [&](const std::vector<detail::LinePath>& list) {
    std::string out;
    for (detail::LinePath path : list) {
      for (PlanPoint& p : path.points) p = {p.x + ox, p.u + oy};
      out += "<path d=\"" + pathData(path, height) + "\"/>\n";
    }
    return out;
  };
  auto style = [&](const std::string& colour) {
    return "fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"" + formatMm(options.strokeMm) + "\"";
  };
  std::string out = header(width, height, "Pop-up card: cut and score lines");
  out += layerOpen("score-valley", "SCORE-VALLEY", style(options.scoreColor)) + paths(lines.valleys) + "</g>\n";
  out += layerOpen("score-mountain", "SCORE-MOUNTAIN", style(options.scoreColor)) + paths(lines.mountains) + "</g>\n";
  out += layerOpen("cut", "CUT", style(options.cutColor)) + paths(lines.innerCuts) + paths(lines.outline) + "</g>\n";
  return out + "</svg>\n";
}

Result<std::string> exportPrintSvg(const Plan& plan, const PrintSvgOptions& options) {
  return guarded("the print SVG export", [&] { return exportPrintSvgUnguarded(plan, options); });
}

Result<std::string> exportCutSvg(const Plan& plan, const CutSvgOptions& options) {
  return guarded("the cutting SVG export", [&] { return exportCutSvgUnguarded(plan, options); });
}

}  // namespace popcard
