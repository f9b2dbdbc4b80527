#include "plots/palette.h"

#include <QPainter>
#include <QPixmap>

#include <array>
#include <cstdint>
#include <utility>

namespace cl::gui {

namespace {

// Okabe-Ito colours (readable for colour-blind users) first, then Tableau ones.
constexpr std::array<QRgb, 12> kSpare = {0xff0072b2, 0xffd55e00, 0xff009e73, 0xffcc79a7, 0xffe69f00, 0xff56b4e9,
                                         0xff8c564b, 0xff7f7f7f, 0xffbcbd22, 0xff17becf, 0xff9467bd, 0xff1f77b4};

struct Named {
  std::string_view name;
  QRgb rgb;
};
constexpr std::array<Named, 18> kNamed = {{
    {"reference", 0xff9a9a9a},
    {"actual", 0xffd62728},
    {"real", 0xff000000},
    {"control", 0xff8c2d04},
    {"x", 0xff1f77b4},
    {"y", 0xffd62728},
    {"z", 0xff2ca02c},
    {"tangent", 0xff0072b2},
    {"circle", 0xffe69f00},
    {"velocity", 0xff009e73},
    {"vector_estimate", 0xffcc79a7},
    {"knot_point", 0xffd55e00},
    {"parametric", 0xff56b4e9},
    {"ccc", 0xff0072b2},
    {"vgccc", 0xff009e73},
    {"cec", 0xffd55e00},
    {"neuro", 0xffcc79a7},
    {"residual", 0xff7b3294},  // measured - simulated (a capture with its simulation)
}};

// FNV-1a: stable across runs and platforms (std::hash is not).
std::uint32_t fnv1a(std::string_view s) {
  std::uint32_t h = 2166136261u;
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 16777619u;
  }
  return h;
}

}  // namespace

QColor modelColor(std::string_view name) {
  for (const Named& n : kNamed)
    if (n.name == name) return QColor::fromRgba(n.rgb);
  return QColor::fromRgba(kSpare[fnv1a(name) % kSpare.size()]);
}

QString modelLabel(std::string_view name) {
  QString s = QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
  s.replace('_', ' ');
  return s;
}

QIcon modelSwatch(std::string_view name) {
  QPixmap pm(14, 14);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setPen(QColor(60, 60, 60));
  p.setBrush(modelColor(name));
  p.drawRect(1, 1, 11, 11);
  return QIcon(pm);
}

}  // namespace cl::gui
