// contourlab-render-icon: renders the application icon (SVG) to square PNGs at build
// time, so the package carries the hicolor sizes without binary files in the tree.
//   contourlab-render-icon ICON.svg OUTDIR SIZE...   -> OUTDIR/SIZExSIZE/contourlab.png
#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: contourlab-render-icon ICON.svg OUTDIR SIZE...\n");
    return 2;
  }
  qputenv("QT_QPA_PLATFORM", "offscreen");  // a build machine has no display
  QGuiApplication app(argc, argv);
  QSvgRenderer svg(QString::fromLocal8Bit(argv[1]));
  if (!svg.isValid()) {
    std::fprintf(stderr, "contourlab-render-icon: cannot read %s\n", argv[1]);
    return 1;
  }
  const QString out = QString::fromLocal8Bit(argv[2]);
  for (int i = 3; i < argc; ++i) {
    bool ok = false;
    const int n = QString(argv[i]).toInt(&ok);
    if (!ok || n < 8 || n > 4096) {
      std::fprintf(stderr, "contourlab-render-icon: bad size %s\n", argv[i]);
      return 2;
    }
    QImage img(n, n, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    svg.render(&p, QRectF(0, 0, n, n));
    p.end();
    const QString dir = QString("%1/%2x%2").arg(out).arg(n);
    QDir().mkpath(dir);
    if (!img.save(dir + "/contourlab.png", "PNG")) {
      std::fprintf(stderr, "contourlab-render-icon: cannot write %s/contourlab.png\n", qPrintable(dir));
      return 1;
    }
  }
  return 0;
}
