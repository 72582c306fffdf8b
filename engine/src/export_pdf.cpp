// The printable PDF template (exports.h), written directly. Why by hand: no well-kept C++ PDF
// library fits a wasm build (PoDoFo drags in freetype, openssl and libxml2; cairo needs pixman
// and freetype; libharu needs zlib and is only recently revived), while the subset needed here
// is small: one content stream per page of straight lines and text in the standard Helvetica
// font (no embedding), uncompressed, with a cross-reference table; the one binary object is
// the optional colour image, deflated or JPEG-coded by stb (image_codec.h).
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

constexpr double kPointsPerMm = 72 / 25.4;

// In points, as viewers and pdfinfo report the standard sizes.
const char* mediaBox(const detail::Paper& paper) {
  if (paper.widthMm == 215.9) return "0 0 612 792";
  if (paper.widthMm == 279.4) return "0 0 792 612";
  return paper.landscape ? "0 0 841.89 595.28" : "0 0 595.28 841.89";
}

std::string pdfString(const std::string& text) {
  std::string out = "(";
  for (char c : text) {
    if (c == '(' || c == ')' || c == '\\') out += '\\';
    out += c;
  }
  return out + ")";
}

std::string rgb(const double c[3]) { return formatMm(c[0]) + " " + formatMm(c[1]) + " " + formatMm(c[2]); }

// One page's content stream, in mm (the first operator scales user space to mm, y up);
// `underlay` (mm operators) is painted before the lines, `overlay` after everything.
std::string contentStream(const detail::Drawing& drawing, const std::string& underlay = {}, const std::string& overlay = {}) {
  char scale[64];
  std::snprintf(scale, sizeof scale, "%.9f 0 0 %.9f 0 0 cm\n", kPointsPerMm, kPointsPerMm);
  std::string out = std::string("q\n") + scale + "0 J 1 j\n" + underlay;
  for (const detail::Stroke& s : drawing.strokes) {
    const detail::InkStyle& style = detail::inkStyle(s.ink);
    out += rgb(style.rgb) + " RG " + formatMm(style.widthMm) + " w [";
    for (size_t i = 0; i < style.dashMm.size(); ++i) out += (i ? " " : "") + formatMm(style.dashMm[i]);
    out += "] 0 d\n";
    for (size_t i = 0; i < s.path.points.size(); ++i)
      out += formatMm(s.path.points[i].x) + " " + formatMm(s.path.points[i].u) + (i == 0 ? " m\n" : " l\n");
    out += s.path.closed ? "s\n" : "S\n";
  }
  for (const detail::Label& label : drawing.labels)
    out += rgb(detail::inkStyle(label.ink).rgb) + " rg BT /F1 " + formatMm(label.sizeMm) + " Tf " + formatMm(label.xMm) + " " + formatMm(label.yMm) + " Td " +
           pdfString(label.text) + " Tj ET\n";
  return out + overlay + "Q\n";
}

std::string rect(double x, double y, double w, double h) {
  return formatMm(x) + " " + formatMm(y) + " " + formatMm(w) + " " + formatMm(h) + " re f\n";
}

// The colour map under the card whose plan origin is at (ox, oy) on the page: the sheet in the
// background colour (unless white, the paper itself), then the image at its plan rectangle.
std::string colourUnderlay(const ColourMap& map, const Plan& plan, double ox, double oy) {
  std::string out;
  const auto& bg = map.backgroundRgb;
  if (bg[0] != 255 || bg[1] != 255 || bg[2] != 255)
    out += formatMm(bg[0] / 255.0) + " " + formatMm(bg[1] / 255.0) + " " + formatMm(bg[2] / 255.0) + " rg " +
           rect(ox, oy - plan.floorDepthMm, plan.widthMm, plan.backHeightMm + plan.floorDepthMm);
  const double w = map.columns * map.pitchMm, h = map.rows * map.pitchMm;
  return out + "q " + formatMm(w) + " 0 0 " + formatMm(h) + " " + formatMm(ox + map.originXMm) + " " +
         formatMm(oy + map.topUMm - h) + " cm /Im1 Do Q\n";
}

// The image XObject: deflated RGB for flat colours, JPEG for photographic ones.
std::string imageObject(const ColourMap& map) {
  const bool flat = map.distinctColours <= 256;
  const std::vector<uint8_t> data = flat ? detail::deflateZlib(map.rgb.data(), map.rgb.size())
                                         : detail::encodeJpeg(map.rgb.data(), map.columns, map.rows, 90);
  return "<< /Type /XObject /Subtype /Image /Width " + std::to_string(map.columns) + " /Height " +
         std::to_string(map.rows) + " /ColorSpace /DeviceRGB /BitsPerComponent 8 /Filter " +
         (flat ? "/FlateDecode" : "/DCTDecode") + " /Length " + std::to_string(data.size()) + " >>\nstream\n" +
         std::string(data.begin(), data.end()) + "\nendstream";
}

// Print-then-cut marks 1..6 mm outside the printable area's corners (exports.h).
std::string registrationMarks(const detail::Paper& paper, double m) {
  const double w = paper.widthMm, h = paper.heightMm, leg = 20, bar = 0.5;
  std::string out = "0 0 0 rg\n" + rect(m - 6, h - m + 1, 5, 5);
  out += rect(w - m + 6 - leg, h - m + 6 - bar, leg, bar) + rect(w - m + 6 - bar, h - m + 6 - leg, bar, leg);
  out += rect(m - 6, m - 6, leg, bar) + rect(m - 6, m - 6, bar, leg);
  return out;
}

// Serialises numbered objects and the cross-reference table whose byte offsets readers seek by.
class PdfWriter {
 public:
  PdfWriter() : out_("%PDF-1.4\n%\xe2\xe3\xcf\xd3\n") {}
  int reserve() { return int(++count_); }
  void object(int number, const std::string& body) {
    if (offsets_.size() < size_t(number)) offsets_.resize(size_t(number), 0);
    offsets_[size_t(number) - 1] = out_.size();
    out_ += std::to_string(number) + " 0 obj\n" + body + "\nendobj\n";
  }
  void stream(int number, const std::string& data) {
    object(number, "<< /Length " + std::to_string(data.size()) + " >>\nstream\n" + data + "\nendstream");
  }
  std::string finish(int root, int info) {
    const size_t xref = out_.size();
    out_ += "xref\n0 " + std::to_string(count_ + 1) + "\n0000000000 65535 f \n";
    char entry[32];
    for (size_t offset : offsets_) {
      std::snprintf(entry, sizeof entry, "%010llu 00000 n \n", static_cast<unsigned long long>(offset));
      out_ += entry;
    }
    out_ += "trailer\n<< /Size " + std::to_string(count_ + 1) + " /Root " + std::to_string(root) + " 0 R /Info " +
            std::to_string(info) + " 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
    return std::move(out_);
  }

 private:
  std::string out_;
  size_t count_ = 0;
  std::vector<size_t> offsets_;
};

}  // namespace

static Result<std::string> exportPdfUnguarded(const Plan& plan, const PdfOptions& options) {
  const Status valid = detail::validatePlanForExport(plan);
  if (!valid.isOk()) return valid;
  if (!std::isfinite(options.marginMm) || options.marginMm < 5 || options.marginMm > 50)
    return Status(ErrorCode::InvalidArgument, "marginMm " + formatMm(options.marginMm) + " is outside [5, 50]");
  for (char c : options.title)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
      return Status(ErrorCode::InvalidArgument, "the PDF title must be printable ASCII (the standard font has no other glyphs)");
  if (options.colour) {
    const Status colour = detail::validateColourMap(*options.colour, plan);
    if (!colour.isOk()) return colour;
  }
  if (options.registrationMarks && options.marginMm < 8)
    return Status(ErrorCode::InvalidArgument, "registration marks need marginMm >= 8 (they lie 1..6 mm outside the margin)");
  const double m = options.marginMm;
  Result<detail::Sheet> sheet = detail::layoutSheet(plan, options.page, m, options.title);
  if (!sheet.isOk()) return sheet.status();
  const detail::Paper paper = sheet.value().paper;
  const double ox = sheet.value().cardOriginXMm, oy = sheet.value().cardOriginYMm;
  std::vector<detail::Drawing> pages{std::move(sheet.value().drawing)};
  if (!sheet.value().complete) {
    pages.emplace_back();
    detail::drawNotes(pages.back(), m, paper.heightMm - m, std::fmin(detail::kColumnMm, paper.widthMm - 2 * m), options.title);
  }

  PdfWriter pdf;
  const int catalog = pdf.reserve(), pagesObject = pdf.reserve(), font = pdf.reserve(), info = pdf.reserve();
  const int image = options.colour ? pdf.reserve() : 0;
  std::string kids;
  std::vector<int> pageObjects;
  for (size_t i = 0; i < pages.size(); ++i) pageObjects.push_back(pdf.reserve()), pdf.reserve();
  for (size_t i = 0; i < pages.size(); ++i) {
    const int object = pageObjects[i], contents = object + 1;
    kids += std::to_string(object) + " 0 R ";
    const bool first = i == 0;
    const std::string images = first && image ? " /XObject << /Im1 " + std::to_string(image) + " 0 R >>" : "";
    pdf.object(object, "<< /Type /Page /Parent " + std::to_string(pagesObject) + " 0 R /MediaBox [" + mediaBox(paper) +
                           "] /Resources << /Font << /F1 " + std::to_string(font) + " 0 R >>" + images + " >> /Contents " +
                           std::to_string(contents) + " 0 R >>");
    pdf.stream(contents, contentStream(pages[i], first && options.colour ? colourUnderlay(*options.colour, plan, ox, oy) : "",
                                       first && options.registrationMarks ? registrationMarks(paper, m) : ""));
  }
  // PrintScaling is a PDF 1.6 key; the catalog's /Version (allowed since 1.4) declares it.
  pdf.object(catalog, "<< /Type /Catalog /Version /1.6 /Pages " + std::to_string(pagesObject) +
                          " 0 R /ViewerPreferences << /PrintScaling /None >> >>");
  pdf.object(pagesObject, "<< /Type /Pages /Kids [" + kids + "] /Count " + std::to_string(pages.size()) + " >>");
  if (image) pdf.object(image, imageObject(*options.colour));
  pdf.object(font, "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding /WinAnsiEncoding >>");
  pdf.object(info, "<< /Title " + pdfString(options.title.empty() ? "Pop-up card template" : options.title) +
                       " /Creator (popcard) /Producer (popcard) >>");
  return pdf.finish(catalog, info);
}

Result<std::string> exportPdf(const Plan& plan, const PdfOptions& options) {
  return guarded("the PDF export", [&] { return exportPdfUnguarded(plan, options); });
}

}  // namespace popcard
