// gui_smoke CONTOURLAB SCENARIO VIEW OUT.png [--expect-error]
// Runs the application in screenshot mode and checks the picture: exit code 0,
// the window's size, many colours and no big blank band (a window that failed
// to draw is one flat colour). With --expect-error: exit code 2, the CLI's
// one-line "error: FILE:LINE:COL: ..." on stderr and no picture written.
#include <QCoreApplication>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSet>

#include <algorithm>
#include <cstdio>

namespace {

int fail(const QString& why) {
  std::fprintf(stderr, "FAIL: %s\n", why.toLocal8Bit().constData());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const QStringList a = app.arguments();
  if (a.size() < 5) return fail("usage: gui_smoke CONTOURLAB SCENARIO VIEW OUT.png [--expect-error]");
  const QString exe = a[1], scenario = a[2], view = a[3], out = a[4];
  const bool expectError = a.size() > 5 && a[5] == "--expect-error";
  QFile::remove(out);
  QProcess p;
  p.setProcessChannelMode(QProcess::SeparateChannels);
  p.start(exe, {scenario, "--screenshot", out, "--view", view});
  if (!p.waitForFinished(150000)) return fail("contourlab did not finish");
  const QString err = QString::fromLocal8Bit(p.readAllStandardError());
  if (expectError) {
    if (p.exitCode() != 2) return fail(QString("exit code %1, expected 2").arg(p.exitCode()));
    const QString want = "error: " + scenario + ":6:3: unknown key 'colour'";
    if (!err.contains(want)) return fail("stderr was: " + err + "\nexpected: " + want);
    if (QFile::exists(out)) return fail("a picture was written for a bad scenario");
    std::printf("ok: %s", err.toLocal8Bit().constData());
    return 0;
  }
  if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
    return fail(QString("exit code %1, stderr: %2").arg(p.exitCode()).arg(err));
  QImage img(out);
  if (img.isNull()) return fail("no PNG at " + out);
  if (img.width() < 1200 || img.height() < 800)
    return fail(QString("picture is %1 x %2").arg(img.width()).arg(img.height()));
  QSet<QRgb> colours;
  int blankRows = 0, maxBlank = 0;
  for (int y = 0; y < img.height(); ++y) {
    const QRgb first = img.pixel(0, y);
    bool flat = true;
    for (int x = 0; x < img.width(); x += 2) {
      const QRgb c = img.pixel(x, y);
      if (c != first) flat = false;
      if (y % 4 == 0) colours.insert(c);
    }
    blankRows = flat ? blankRows + 1 : 0;
    maxBlank = std::max(maxBlank, blankRows);
  }
  if (colours.size() < 64) return fail(QString("only %1 colours: blank window?").arg(colours.size()));
  if (maxBlank > img.height() / 4) return fail(QString("%1 flat rows in a row").arg(maxBlank));
  std::printf("ok: %s %d x %d, %d colours\n", out.toLocal8Bit().constData(), img.width(), img.height(),
              static_cast<int>(colours.size()));
  return 0;
}
