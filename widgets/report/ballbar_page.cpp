#include "report/ballbar_page.h"

#include <QDateTime>
#include <QFontMetricsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainterPath>
#include <QPdfWriter>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "util/format.h"

namespace cl::report {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kDivisions = 3;  // rings either side of the zero ring

QString q(const std::string& s) { return QString::fromStdString(s); }
QString sig(double v, int digits) { return q(formatSignificant(v, digits)); }
QString um(double mm) { return sig(mm * 1000, 3); }

double niceCeil(double v) {
  if (!(v > 0)) return 1;
  const double e = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * e >= v * (1 - 1e-12)) return m * e;
  return 10 * e;
}

// Fonts scale with the width of the page, not with the device's resolution.
QFont font(double px, bool bold = false) {
  QFont f("Sans Serif");
  f.setPixelSize(std::max(1, static_cast<int>(std::lround(px))));
  f.setBold(bold);
  return f;
}

struct Table {
  QStringList header;
  std::vector<QStringList> rows;
  std::vector<double> widths;  // fractions of the table width
  int labelColumns = 1;        // left aligned; the rest right aligned
  std::vector<QColor> rowColor;  // text colour per row (empty: black)
};

// Draws the table at y; returns its height.
double drawTable(QPainter& p, const Table& t, double x, double y, double w, double em) {
  const double rowH = 1.55 * em, pad = 0.35 * em;
  double yy = y;
  auto row = [&](const QStringList& cells, bool head, const QColor& color, bool shade) {
    if (head) p.fillRect(QRectF(x, yy, w, rowH), QColor(225, 230, 238));
    else if (shade) p.fillRect(QRectF(x, yy, w, rowH), QColor(245, 246, 248));
    p.setFont(font(em, head));
    p.setPen(color);
    double cx = x;
    for (int c = 0; c < cells.size() && c < static_cast<int>(t.widths.size()); ++c) {
      const double cw = t.widths[static_cast<std::size_t>(c)] * w;
      const int align = (c < t.labelColumns ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter;
      p.drawText(QRectF(cx + pad, yy, cw - 2 * pad, rowH), align, cells[c]);
      cx += cw;
    }
    p.setPen(QPen(QColor(185, 185, 185), std::max(0.5, em / 14)));
    p.drawLine(QPointF(x, yy + rowH), QPointF(x + w, yy + rowH));
    yy += rowH;
  };
  row(t.header, true, Qt::black, false);
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    row(t.rows[i], false, i < t.rowColor.size() ? t.rowColor[i] : QColor(Qt::black), i % 2 == 1);
  return yy - y;
}

// One direction's polar plot in the square `box`: zero ring = the LSQ circle of
// both directions, kDivisions rings either side, `div` um per ring.
void drawPolar(QPainter& p, const QRectF& box, const analysis::CircularTestResult& r, std::size_t run, double div,
               double em) {
  const QPointF c = box.center();
  const double Rp = 0.5 * box.width() - 1.6 * em;  // room for the angle labels
  const double rho0 = 0.55 * Rp, step = 0.4 * Rp / kDivisions;
  const double line = std::max(0.5, em / 12);
  // Rings and spokes.
  for (int i = -kDivisions; i <= kDivisions; ++i) {
    const double rr = rho0 + i * step;
    p.setPen(i == 0 ? QPen(QColor(90, 90, 90), 1.8 * line) : QPen(QColor(190, 190, 190), line, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(c, rr, rr);
  }
  p.setFont(font(0.8 * em));
  for (int deg = 0; deg < 360; deg += 30) {
    const double a = deg * kPi / 180;
    const QPointF u(std::cos(a), -std::sin(a));
    p.setPen(QPen(QColor(215, 215, 215), line));
    p.drawLine(c + u * (rho0 - kDivisions * step), c + u * (rho0 + kDivisions * step));
    p.setPen(QColor(90, 90, 90));
    const QPointF at = c + u * (Rp + 0.9 * em);
    p.drawText(QRectF(at.x() - 2 * em, at.y() - 0.7 * em, 4 * em, 1.4 * em), Qt::AlignCenter,
               QString::number(deg) + QChar(0x00B0));
  }
  // Ring labels along the 90 deg spoke's right side.
  p.setFont(font(0.7 * em));
  for (int i = -kDivisions; i <= kDivisions; ++i) {
    const double rr = rho0 + i * step;
    p.setPen(i == 0 ? QColor(40, 40, 40) : QColor(120, 120, 120));
    const QString t = i == 0 ? QString("0") : (i > 0 ? "+" : "") + sig(i * div, 3);
    p.drawText(QRectF(c.x() + 0.2 * em, c.y() - rr - 1.1 * em, 4 * em, 1.1 * em), Qt::AlignLeft | Qt::AlignBottom, t);
  }
  // The trace: per 0.2 deg bin the smallest and the largest dr, in the order they come.
  std::vector<double> ang, dr;
  deviationAboutLsq(r, run, ang, dr);
  const int nb = 1800;
  std::vector<int> lo(nb, -1), hi(nb, -1);
  for (std::size_t i = 0; i < dr.size(); ++i) {
    const int b = std::clamp(static_cast<int>(ang[i] / 360 * nb), 0, nb - 1);
    if (lo[b] < 0 || dr[i] < dr[static_cast<std::size_t>(lo[b])]) lo[b] = static_cast<int>(i);
    if (hi[b] < 0 || dr[i] > dr[static_cast<std::size_t>(hi[b])]) hi[b] = static_cast<int>(i);
  }
  std::vector<int> keep;
  for (int b = 0; b < nb; ++b) {
    if (lo[b] < 0) continue;
    keep.push_back(std::min(lo[b], hi[b]));
    if (hi[b] != lo[b]) keep.push_back(std::max(lo[b], hi[b]));
  }
  std::sort(keep.begin(), keep.end());
  QPainterPath path;
  const double perMm = step / (div * 1e-3);
  for (std::size_t j = 0; j < keep.size(); ++j) {
    const std::size_t i = static_cast<std::size_t>(keep[j]);
    const double a = ang[i] * kPi / 180;
    const double rho = std::max(0.0, rho0 + dr[i] * perMm);
    const QPointF pt = c + QPointF(rho * std::cos(a), -rho * std::sin(a));
    if (j == 0) path.moveTo(pt);
    else path.lineTo(pt);
  }
  const int d = r.runs[run].direction;
  p.setPen(QPen(directionColor(d), 1.6 * line));
  p.drawPath(path);
}

}  // namespace

QColor directionColor(int direction) { return direction > 0 ? QColor(31, 119, 180) : QColor(214, 39, 40); }

void deviationAboutLsq(const analysis::CircularTestResult& r, std::size_t run, std::vector<double>& angleDeg,
                       std::vector<double>& dr) {
  const analysis::Circle2& c = r.report.lsqBoth;
  const analysis::CircularTestRun& tr = r.runs[run];
  angleDeg = r.report.runs[run].data.angleDeg;
  dr.resize(tr.p.size());
  for (std::size_t i = 0; i < tr.p.size(); ++i) dr[i] = std::hypot(tr.p[i] - c.cx, tr.q[i] - c.cy) - c.r;
}

double ballbarDivisionUm(const analysis::CircularTestResult& r) {
  double peak = 0;
  std::vector<double> a, dr;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    deviationAboutLsq(r, i, a, dr);
    for (double v : dr) peak = std::max(peak, std::fabs(v));
  }
  return niceCeil(std::max(peak * 1000, 1e-4) / kDivisions);
}

void drawBallbarPage(QPainter& p, const QRectF& area, const analysis::CircularTestResult& r, const QString& title) {
  const analysis::BallbarReport& rep = r.report;
  // LSQ centres as offsets from the nominal centre, um to 0.01.
  auto offset = [&](const analysis::Circle2& c) {
    auto f = [](double mm) {
      const double v = std::round(mm * 1e5) / 100;
      return v == 0 ? QString("0") : sig(v, 4);
    };
    return "(" + f(c.cx - rep.nominal.cx) + ", " + f(c.cy - rep.nominal.cy) + ")";
  };
  const double W = area.width(), x0 = area.left();
  const double em = W / 62;  // body text size
  double y = area.top();
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::black);
  p.setFont(font(1.9 * em, true));
  p.drawText(QRectF(x0, y, W, 2.6 * em), Qt::AlignLeft | Qt::AlignVCenter, title);
  y += 2.7 * em;
  const std::size_t samples = r.runs.empty() ? 0 : r.runs.front().p.size();
  p.setFont(font(em));
  p.setPen(QColor(60, 60, 60));
  p.drawText(QRectF(x0, y, W, 1.5 * em), Qt::AlignLeft | Qt::AlignVCenter,
             QString("Circular test (ISO 230-4): R %1 mm, centre (%2, %3) mm, plane %4, feed %5 mm/s (%6 mm/min), "
                     "%7 samples per direction")
                 .arg(sig(r.spec.radius, 6), sig(rep.nominal.cx, 6), sig(rep.nominal.cy, 6), q(r.spec.plane),
                      sig(r.feed, 4), sig(r.feed * 60, 4))
                 .arg(samples));
  y += 1.6 * em;
  p.setPen(QPen(QColor(150, 150, 150), std::max(0.5, em / 12)));
  p.drawLine(QPointF(x0, y + 0.3 * em), QPointF(x0 + W, y + 0.3 * em));
  y += 0.9 * em;

  // The polar plots, one per direction, side by side.
  const double div = ballbarDivisionUm(r);
  const double gap = 1.5 * em;
  const double side = r.runs.size() > 1 ? (W - gap) / 2 : std::min(W, 0.6 * W);
  for (std::size_t i = 0; i < r.runs.size() && i < 2; ++i) {
    const double bx = x0 + static_cast<double>(i) * (side + gap);
    const analysis::BallbarRunFigures& f = rep.runs[i];
    const int d = f.direction;
    p.setFont(font(1.15 * em, true));
    p.setPen(directionColor(d));
    p.drawText(QRectF(bx, y, side, 1.6 * em), Qt::AlignHCenter | Qt::AlignVCenter,
               QString("%1 (%2)   G = %3 µm")
                   .arg(q(analysis::directionName(d)), d > 0 ? "counter-clockwise" : "clockwise", um(f.data.fig.circularDeviation)));
    drawPolar(p, QRectF(bx, y + 1.6 * em, side, side), r, i, div, em);
  }
  y += 1.6 * em + side + 0.3 * em;
  p.setFont(font(0.9 * em));
  p.setPen(QColor(60, 60, 60));
  p.drawText(QRectF(x0, y, W, 2.6 * em), Qt::AlignLeft | Qt::TextWordWrap,
             QString("Radial deviation magnified: %1 µm per division. The bold ring is the least-squares circle of "
                     "both directions (R %2 mm, its centre offset %3 µm from the nominal one); outwards is positive.")
                 .arg(sig(div, 3), sig(rep.lsqBoth.r, 8), offset(rep.lsqBoth)));
  y += 2.8 * em;

  // The ISO 230-4 figures.
  Table fig;
  fig.header = {"run", "G µm", "F max µm", "F min µm", "min zone µm", "LSQ centre offset µm", "LSQ radius mm"};
  fig.widths = {0.1, 0.12, 0.13, 0.13, 0.14, 0.22, 0.16};
  for (const analysis::BallbarRunFigures& f : rep.runs) {
    const analysis::BallbarFigures& g = f.data.fig;
    fig.rows.push_back({q(analysis::directionName(f.direction)), um(g.circularDeviation), um(g.radialDevMax),
                        um(g.radialDevMin), um(f.minZone.width()),
                        offset(g.lsq), sig(g.lsq.r, 8)});
    fig.rowColor.push_back(directionColor(f.direction));
  }
  fig.rows.push_back({"both", um(rep.Gb), "", "", "", offset(rep.lsqBoth), sig(rep.lsqBoth.r, 8)});
  fig.rowColor.push_back(Qt::black);
  y += drawTable(p, fig, x0, y, W, 0.95 * em) + 0.4 * em;
  p.setFont(font(em, true));
  p.setPen(Qt::black);
  p.drawText(QRectF(x0, y, W, 1.5 * em), Qt::AlignLeft | Qt::AlignVCenter,
             QString("G(b) = %1 µm    H (circular hysteresis) = %2 µm").arg(um(rep.Gb), um(rep.H)));
  y += 2.0 * em;

  // The ranked diagnosis.
  if (rep.fit.poor) {
    p.setFont(font(em, true));
    p.setPen(QColor(190, 0, 0));
    const QString note = "Poor fit: " + q(rep.fit.note) + ". Values marked (?) are not reliable.";
    const QRectF br = p.boundingRect(QRectF(x0, y, W, 10 * em), Qt::TextWordWrap, note);
    p.drawText(QRectF(x0, y, W, br.height()), Qt::TextWordWrap, note);
    y += br.height() + 0.4 * em;
  }
  Table dg;
  dg.header = {"#", "diagnosis", "value", "unit", "share of G(b)"};
  dg.widths = {0.06, 0.46, 0.18, 0.12, 0.18};
  dg.labelColumns = 2;
  int rank = 0;
  for (const analysis::Diagnosis* d : rep.ranked())
    dg.rows.push_back({QString::number(++rank), q(d->label), q(analysis::diagnosisValueText(*d, rep.fit.poor)),
                       q(d->unit == "um" ? std::string("µm") : d->unit == "um/m" ? std::string("µm/m") : d->unit),
                       q(analysis::diagnosisShareText(*d))});
  y += drawTable(p, dg, x0, y, W, 0.95 * em) + 0.6 * em;
  p.setFont(font(0.8 * em));
  p.setPen(QColor(110, 110, 110));
  p.drawText(QRectF(x0, y, W, 2.4 * em), Qt::AlignLeft | Qt::TextWordWrap,
             QString("Shares are the peak-to-valley each term adds to dr against G(b); overlapping terms can add up "
                     "to more than 100 %. Residual after the fit: %1 µm rms. Methods: docs/ballbar.md.")
                 .arg(sig(rep.fit.residualRmsUm, 3)));
  p.restore();
}

bool writeBallbarPdf(const analysis::CircularTestResult& r, const QString& title, const QString& file,
                     QString* error) {
  QSaveFile out(file);
  if (!out.open(QIODevice::WriteOnly)) {
    if (error) *error = "cannot write " + file + ": " + out.errorString();
    return false;
  }
  {
    QPdfWriter writer(&out);
    writer.setResolution(300);
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(15, 12, 15, 12),
                                     QPageLayout::Millimeter));
    writer.setTitle(title);
    writer.setCreator("ContourLab");
    QPainter p;
    if (!p.begin(&writer)) {
      if (error) *error = "cannot write " + file + ": the PDF writer did not start";
      return false;
    }
    drawBallbarPage(p, QRectF(0, 0, writer.width(), writer.height()), r, title);
    p.end();
  }
  if (!out.commit()) {
    if (error) *error = "cannot write " + file + ": " + out.errorString();
    return false;
  }
  return true;
}

}  // namespace cl::report
