// The PDF report of a run: a real PDF, A4, more than one page for the default
// scenario (title and table, then the plots), the scenario's name as its title.
#include <gtest/gtest.h>

#include <QTableWidget>

#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>

#include "export/report_pdf.h"
#include "plots/polar_plot.h"
#include "util/format.h"
#include "window/central_views.h"
#include "runner/sim_runner.h"
#include "widget_test_util.h"
#include "window/main_window.h"
#include "util/number_format.h"
#include "panels/results_panel.h"

using namespace cl;
using namespace cl::gui;

namespace {

using test::readAll;

// Page objects ("/Type /Page", not "/Type /Pages").
int pageCount(const QByteArray& pdf) {
  return static_cast<int>(QString::fromLatin1(pdf).count(QRegularExpression("/Type\\s*/Page(?![s])")));
}

QString utf16be(const QByteArray& b) {
  QString s;
  for (qsizetype i = 2; i + 1 < b.size(); i += 2)
    s += QChar(static_cast<char16_t>((static_cast<unsigned char>(b[i]) << 8) | static_cast<unsigned char>(b[i + 1])));
  return s;
}

// The info dictionary's Title. Qt writes it as UTF-16BE (BOM FE FF) in a literal
// string with backslash escapes, or in a hex string; both are decoded.
QString pdfTitle(const QByteArray& pdf) {
  const qsizetype at = pdf.indexOf("/Title");
  if (at < 0) return {};
  qsizetype i = at + 6;
  while (i < pdf.size() && pdf[i] == ' ') ++i;
  QByteArray b;
  if (i < pdf.size() && pdf[i] == '<') {
    const qsizetype end = pdf.indexOf('>', i);
    b = QByteArray::fromHex(pdf.mid(i + 1, end - i - 1));
  } else if (i < pdf.size() && pdf[i] == '(') {
    for (++i; i < pdf.size() && pdf[i] != ')'; ++i) {
      if (pdf[i] != '\\') {
        b += pdf[i];
        continue;
      }
      const char c = pdf[++i];
      if (c >= '0' && c <= '7') {  // up to three octal digits
        int v = 0, n = 0;
        while (n < 3 && pdf[i] >= '0' && pdf[i] <= '7') v = v * 8 + (pdf[i++] - '0'), ++n;
        --i;
        b += static_cast<char>(v);
      } else {
        b += c == 'n' ? '\n' : c == 'r' ? '\r' : c == 't' ? '\t' : c;
      }
    }
  }
  return b.startsWith("\xFE\xFF") ? utf16be(b) : QString::fromLatin1(b);
}

}  // namespace

TEST(Report, DefaultScenarioWritesAMultiPagePdfTitledWithTheScenario) {
  MainWindow w{WindowOptions{false}};
  w.show();
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  ASSERT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
  const RunOutputPtr out = w.runner()->latest();
  const QString file = test::tempDir() + "/report.pdf";
  QString err;
  ASSERT_TRUE(w.exportReport(file, &err)) << err.toStdString();
  // CONTOURLAB_REPORT_OUT=FILE keeps a copy to look at (docs/gui.md).
  if (qEnvironmentVariableIsSet("CONTOURLAB_REPORT_OUT")) {
    QFile::remove(qEnvironmentVariable("CONTOURLAB_REPORT_OUT"));
    QFile::copy(file, qEnvironmentVariable("CONTOURLAB_REPORT_OUT"));
  }
  const QByteArray pdf = readAll(file);
  ASSERT_TRUE(pdf.startsWith("%PDF-")) << pdf.left(16).toStdString();
  // Title, table and four or more plots at 0.6 x page width cannot share one page.
  EXPECT_GE(pageCount(pdf), 2);
  EXPECT_EQ(pdfTitle(pdf).toStdString(), out->scenario.name);
  // A4 is 595 x 842 points.
  EXPECT_TRUE(QString::fromLatin1(pdf).contains(QRegularExpression("/MediaBox\\s*\\[0 0 595\\.?\\d* 841\\.?\\d*|/MediaBox\\s*\\[0 0 595\\.?\\d* 842")));
}

TEST(Report, MetricsTableHasTheResultsDockRowsAndPaperColumns) {
  // A paper preset: ours, the paper's number and the ratio.
  MainWindow w{WindowOptions{false}};
  w.show();
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  ASSERT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
  RunOutput out = *w.runner()->latest();
  const ReportTable plain = metricsTable(out);
  ASSERT_EQ(plain.header.size(), 2);
  EXPECT_EQ(plain.rows[0][0].toStdString(), "Contour error peak [µm]");
  const double peakUm = out.metrics["contour_error"]["peak_mm"].get<double>() * 1000;
  // The number as the Results dock shows it (one readout format, issue 17).
  EXPECT_EQ(plain.rows[0][1], formatReadout(peakUm));
  EXPECT_EQ(plain.rows[0][1], w.resultsPanel()->table()->item(0, 1)->text());

  out.scenario.paper = Json{{"source", "test"}, {"values", {{"contour_error.peak_mm", peakUm / 2000}}}};
  const ReportTable paper = metricsTable(out);
  ASSERT_EQ(paper.header.size(), 4);
  EXPECT_EQ(paper.rows[0][2], formatReadout(peakUm / 2));
  EXPECT_EQ(paper.rows[0][3].toStdString(), "2");  // formatReadout: a whole number in full
  EXPECT_EQ(paper.rows.size(), plain.rows.size());
}

TEST(Report, UnwritableFileIsAnError) {
  QString err;
  Report r;
  r.title = "x";
  EXPECT_FALSE(writeReportPdf(r, "/nonexistent-folder/r.pdf", &err));
  EXPECT_TRUE(err.startsWith("cannot write /nonexistent-folder/r.pdf")) << err.toStdString();
}

TEST(Report, CircularTestReportHasTheBallbarPage) {
  // File > Export report of the combined ballbar preset: after the run's pages the
  // ballbar page (both directions, the figures, the ranked diagnosis), whose text
  // holds the G(b) of the polar view's analysis.
  MainWindow w{WindowOptions{false}};
  w.show();
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/ballbar/combined.json"))));
  ASSERT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
  const QString file = test::tempDir() + "/ballbar_report.pdf";
  QString err;
  ASSERT_TRUE(w.exportReport(file, &err)) << err.toStdString();
  const PolarPlot* polar = w.views()->polar();
  ASSERT_TRUE(polar->circularTestResult().has_value());
  const cl::analysis::BallbarReport& rep = polar->circularTestResult()->report;
  const QByteArray pdf = readAll(file);
  ASSERT_TRUE(pdf.startsWith("%PDF-"));
  // Title and table page(s), the plots, and the ballbar page.
  EXPECT_GE(pageCount(pdf), 3);
  if (QStandardPaths::findExecutable("pdftotext").isEmpty()) GTEST_SKIP() << "pdftotext (poppler-utils) not installed";
  QProcess p;
  p.start("pdftotext", {"-layout", file, "-"});
  ASSERT_TRUE(p.waitForFinished(30000));
  const QString text = QString::fromUtf8(p.readAllStandardOutput());
  EXPECT_TRUE(text.contains("Circular test: ")) << text.toStdString();
  const QString gb = QString::fromStdString(cl::formatSignificant(rep.Gb * 1000, 3));
  EXPECT_TRUE(text.contains("G(b) = " + gb + " µm")) << gb.toStdString() << "\n" << text.toStdString();
  for (const char* label : {"Servo mismatch (X lags Y)", "Backlash X", "Squareness XY", "Scale mismatch X - Y"})
    EXPECT_TRUE(text.contains(label)) << label;
  // The ballbar page is the last one: its diagnosis comes after everything else.
  EXPECT_GT(text.lastIndexOf("Scale mismatch X - Y"), text.lastIndexOf("Tracking error of each axis"));
}
