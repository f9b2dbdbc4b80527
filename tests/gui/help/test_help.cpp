// Help in the window: the user guide, the docks' "?" buttons, About.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QScrollBar>
#include <QTest>
#include <QTextBrowser>
#include <QTextDocument>
#include <QToolButton>

#include "contourlab_version.h"
#include "help/about.h"
#include "help/dock_help.h"
#include "help/help_browser.h"
#include "help/help_sections.h"
#include "window/main_window.h"

using namespace cl;

namespace {

QString sourceGuide() { return QString(CONTOURLAB_SOURCE_DIR) + "/docs/user-guide.md"; }

}  // namespace

TEST(HelpSlug, GithubStyle) {
  EXPECT_EQ(help::slugOf("The Path dock"), "the-path-dock");
  EXPECT_EQ(help::slugOf("Reading the XY magnified and polar plots"), "reading-the-xy-magnified-and-polar-plots");
  EXPECT_EQ(help::slugOf("The papers' presets"), "the-papers-presets");
  EXPECT_EQ(help::slugOf("G-code, DXF and CSV import"), "g-code-dxf-and-csv-import");
  EXPECT_EQ(help::dockSection("control"), "the-control-dock");
  EXPECT_EQ(help::dockSection("nonsense"), "");
}

TEST(HelpGuide, HasEverySectionTheProgramOpens) {
  help::HelpBrowser b;
  ASSERT_TRUE(b.load(sourceGuide()));
  const QStringList have = b.sections();
  for (const QString& s : help::knownSections()) EXPECT_TRUE(have.contains(s)) << s.toStdString();
  // The issue's list of topics, as headings of the guide.
  EXPECT_GE(have.size(), 18);
  // Markdown really rendered: a heading block, no raw "##" left.
  EXPECT_FALSE(b.browser()->toPlainText().contains("## "));
  EXPECT_TRUE(b.browser()->toPlainText().contains("The Machine dock"));
}

TEST(HelpGuide, MissingFileSaysWhereItLooked) {
  help::HelpBrowser b;
  EXPECT_FALSE(b.load("/nonexistent/user-guide.md"));
  EXPECT_TRUE(b.browser()->toPlainText().contains("was not found"));
  EXPECT_FALSE(b.showSection("first-run"));
}

TEST(HelpGuide, FoundFromTheEnvironment) {
  // CONTOURLAB_GUIDE is set by ctest to the source guide.
  EXPECT_EQ(help::findGuide(), QFileInfo(sourceGuide()).canonicalFilePath());
}

TEST(HelpGuide, ShowSectionScrollsItIntoView) {
  help::HelpBrowser b;
  ASSERT_TRUE(b.load(sourceGuide()));
  b.resize(600, 300);  // far shorter than the guide
  b.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&b));
  EXPECT_TRUE(b.isSectionVisible("first-run"));
  EXPECT_FALSE(b.isSectionVisible("ballbar"));
  // The 1600 px screenshots are scaled to the text's width: no sideways scrolling.
  EXPECT_EQ(b.browser()->horizontalScrollBar()->maximum(), 0);
  ASSERT_TRUE(b.showSection("ballbar"));
  QApplication::processEvents();
  EXPECT_TRUE(b.isSectionVisible("ballbar"));
  EXPECT_FALSE(b.isSectionVisible("first-run"));
  EXPECT_EQ(b.currentSection(), "ballbar");
  EXPECT_FALSE(b.showSection("no-such-heading"));
  EXPECT_EQ(b.currentSection(), "ballbar");
}

TEST(HelpWindow, EachDockQuestionMarkOpensItsSection) {
  gui::MainWindow w(gui::WindowOptions{false});
  w.resize(1024, 700);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const QList<QDockWidget*> docks = w.findChildren<QDockWidget*>();
  ASSERT_EQ(docks.size(), 6);  // Path, Machine, Control, Cutting, Results, Tuning
  for (QDockWidget* d : docks) {
    const QString name = d->objectName().mid(5);
    auto* bar = qobject_cast<help::DockTitleBar*>(d->titleBarWidget());
    ASSERT_NE(bar, nullptr) << name.toStdString();
    EXPECT_EQ(bar->section(), help::dockSection(name));
    w.raiseDock(name);
    QApplication::processEvents();
    // Start from the end of the guide, so opening the section has to scroll to it.
    if (auto* open = w.findChild<help::HelpBrowser*>("helpBrowser")) {
      QScrollBar* sb = open->browser()->verticalScrollBar();
      sb->setValue(sb->maximum());
      QApplication::processEvents();
    }
    QToolButton* q = bar->helpButton();
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->text(), "?");
    QTest::mouseClick(q, Qt::LeftButton);
    QApplication::processEvents();
    auto* b = w.findChild<help::HelpBrowser*>("helpBrowser");
    ASSERT_NE(b, nullptr);
    EXPECT_TRUE(b->isVisible());
    EXPECT_EQ(b->currentSection(), help::dockSection(name)) << name.toStdString();
    EXPECT_TRUE(b->isSectionVisible(help::dockSection(name))) << name.toStdString();
  }
  // One guide window, reused.
  EXPECT_EQ(w.findChildren<help::HelpBrowser*>().size(), 1);
}

TEST(HelpWindow, HelpMenuHasTheGuideAndAbout) {
  gui::MainWindow w(gui::WindowOptions{false});
  QMenu* helpMenu = nullptr;
  for (QAction* a : w.menuBar()->actions())
    if (a->text() == "&Help") helpMenu = a->menu();
  ASSERT_NE(helpMenu, nullptr);
  QAction* guide = nullptr;
  QStringList texts;
  for (QAction* a : helpMenu->actions()) {
    texts << a->text();
    if (a->text() == "&User guide") guide = a;
  }
  EXPECT_TRUE(texts.contains("&About ContourLab"));
  ASSERT_NE(guide, nullptr);
  EXPECT_EQ(guide->shortcut(), QKeySequence(QKeySequence::HelpContents));
  guide->trigger();
  auto* b = w.findChild<help::HelpBrowser*>("helpBrowser");
  ASSERT_NE(b, nullptr);
  EXPECT_TRUE(b->isVisible());
  EXPECT_FALSE(b->browser()->document()->isEmpty());
  EXPECT_EQ(b->file(), QFileInfo(sourceGuide()).canonicalFilePath());
}

TEST(HelpAbout, VersionAndLicences) {
  const QString t = help::aboutText();
  EXPECT_TRUE(t.contains(QString("ContourLab ") + CONTOURLAB_PROJECT_VERSION)) << t.toStdString();
  EXPECT_TRUE(t.contains(QString(CONTOURLAB_VERSION_FULL).toHtmlEscaped()));
  EXPECT_TRUE(t.contains("GPL-3.0-or-later"));
  // Each library with the licence it is under.
  const QList<QPair<QString, QString>> want = {{"Qt", "LGPL-3.0"},       {"QCustomPlot", "GPL-3.0-or-later"},
                                               {"Eigen", "MPL-2.0"},     {"nlohmann-json", "MIT"},
                                               {"dxflib", "GPL-2.0-or-later"}, {"NLopt", "LGPL-2.1-or-later"}};
  const auto libs = help::libraries();
  for (const auto& [name, licence] : want) {
    bool found = false;
    for (const auto& l : libs)
      if (l.name == name) {
        found = true;
        EXPECT_TRUE(l.licence.contains(licence)) << name.toStdString();
        EXPECT_TRUE(t.contains(name)) << name.toStdString();
      }
    EXPECT_TRUE(found) << name.toStdString();
  }
  // The versions the build found are shown (Qt's is the running one).
  EXPECT_TRUE(t.contains(qVersion()));
  for (const auto& l : libs) {
    if (l.name == "QCustomPlot" || l.name == "Eigen" || l.name == "dxflib") {
      EXPECT_FALSE(l.version.isEmpty()) << l.name.toStdString();
    }
  }
}
