// DXF R12 (exports.h): the oldest ASCII dialect, which every cutter and CAD import reads.
// $INSUNITS is an R2000 header variable; R12 readers skip it, newer ones (and Silhouette,
// LightBurn) use it to import at 1 unit = 1 mm instead of guessing inches.
#include <initializer_list>
#include <string>
#include <utility>

#include "export_graph.h"
#include "popcard/exports.h"

namespace popcard {

using detail::formatMm;

namespace {

// One group: code line, value line.
void group(std::string& out, int code, const std::string& value) { out += std::to_string(code) + "\n" + value + "\n"; }

// Groups in order: DXF is a flat list of them, so a record reads best as its list.
void groups(std::string& out, std::initializer_list<std::pair<int, std::string>> items) {
  for (const auto& [code, value] : items) group(out, code, value);
}

void lineType(std::string& out, const std::string& name, const std::string& description, const std::vector<double>& dashes) {
  groups(out, {{0, "LTYPE"}, {2, name}, {70, "0"}, {3, description}, {72, "65"}, {73, std::to_string(dashes.size())}});
  double total = 0;
  for (double d : dashes) total += d < 0 ? -d : d;
  group(out, 40, formatMm(total));
  for (double d : dashes) group(out, 49, formatMm(d));
}

void layer(std::string& out, const std::string& name, int colour, const std::string& type) {
  groups(out, {{0, "LAYER"}, {2, name}, {70, "0"}, {62, std::to_string(colour)}, {6, type}});
}

}  // namespace

static Result<std::string> exportDxfUnguarded(const Plan& plan, const DxfOptions&) {
  const Status valid = detail::validatePlanForExport(plan);
  if (!valid.isOk()) return valid;
  const detail::PlanLines lines = detail::planLines(detail::buildPlanGraph(plan));
  std::string out;
  groups(out, {{0, "SECTION"}, {2, "HEADER"},
               {9, "$ACADVER"}, {1, "AC1009"},
               {9, "$INSUNITS"}, {70, "4"},
               {9, "$EXTMIN"}, {10, "0"}, {20, "0"},
               {9, "$EXTMAX"}, {10, formatMm(plan.widthMm)}, {20, formatMm(plan.backHeightMm + plan.floorDepthMm)},
               {0, "ENDSEC"}});
  groups(out, {{0, "SECTION"}, {2, "TABLES"}, {0, "TABLE"}, {2, "LTYPE"}, {70, "3"}});
  lineType(out, "CONTINUOUS", "Solid line", {});
  // The printed templates' patterns, mm: dash-dot for mountains, dashes for valleys.
  lineType(out, "DASHDOT", "Dash dot __ . __ .", {4, -1.2, 0.6, -1.2});
  lineType(out, "DASHED", "Dashed __ __ __", {3, -1.5});
  groups(out, {{0, "ENDTAB"}, {0, "TABLE"}, {2, "LAYER"}, {70, "3"}});
  layer(out, "CUT", 7, "CONTINUOUS");
  layer(out, "MOUNTAIN", 1, "DASHDOT");
  layer(out, "VALLEY", 5, "DASHED");
  groups(out, {{0, "ENDTAB"}, {0, "ENDSEC"}});

  groups(out, {{0, "SECTION"}, {2, "ENTITIES"}});
  auto polylines = [&](const std::vector<detail::LinePath>& paths, const std::string& layerName) {
    for (const detail::LinePath& path : paths) {
      groups(out, {{0, "POLYLINE"}, {8, layerName}, {66, "1"}, {10, "0"}, {20, "0"}, {30, "0"},
                   {70, path.closed ? "1" : "0"}});
      for (const PlanPoint& p : path.points)
        groups(out, {{0, "VERTEX"}, {8, layerName}, {10, formatMm(p.x)},
                     {20, formatMm(p.u + plan.floorDepthMm)}, {30, "0"}});
      groups(out, {{0, "SEQEND"}, {8, layerName}});
    }
  };
  polylines(lines.valleys, "VALLEY");
  polylines(lines.mountains, "MOUNTAIN");
  polylines(lines.innerCuts, "CUT");
  polylines(lines.outline, "CUT");
  groups(out, {{0, "ENDSEC"}, {0, "EOF"}});
  return out;
}

Result<std::string> exportDxf(const Plan& plan, const DxfOptions& options) {
  return guarded("the DXF export", [&] { return exportDxfUnguarded(plan, options); });
}

}  // namespace popcard
