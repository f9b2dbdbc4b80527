// Help > User guide: docs/user-guide.md rendered by QTextBrowser (Markdown), with an
// anchor on every heading so a dock's "?" can open the guide at its section and the
// guide's own "#section" links work.
#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>

class QTextBrowser;
class QLabel;

namespace cl::help {

// The anchor of a heading, as GitHub makes it: lower case, punctuation dropped,
// spaces to hyphens ("Reading the XY magnified and polar plots" ->
// "reading-the-xy-magnified-and-polar-plots", "The papers' presets" -> "the-papers-presets").
QString slugOf(const QString& heading);

// Where the guide is looked for, first match wins: $CONTOURLAB_GUIDE; installed
// (BINDIR/../share/contourlab/help/user-guide.md); the build tree
// (BUILD/app/gui/../../../docs); the source tree the program was built from.
QStringList guideCandidates();
// The first candidate that exists, or empty.
QString findGuide();

class HelpBrowser : public QWidget {
  Q_OBJECT
 public:
  explicit HelpBrowser(QWidget* parent = nullptr);

  // Reads a Markdown file (its images relative to its folder); false and a message
  // in the window when it cannot be read.
  bool load(const QString& file);
  QString file() const { return file_; }
  // The heading anchors of the loaded guide, in order.
  QStringList sections() const { return sections_; }
  // Scrolls the heading `anchor` to the top; false if the guide has no such heading.
  bool showSection(const QString& anchor);
  // The section last shown by showSection (or a followed "#" link); empty: the top.
  QString currentSection() const { return current_; }
  // True when the heading `anchor` is inside the visible part of the text.
  bool isSectionVisible(const QString& anchor) const;
  QTextBrowser* browser() const { return text_; }

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;  // the text's resize: fitImages

 private:
  void addHeadingAnchors();
  // Pictures wider than the text are shown at the text's width (screenshots are
  // 1600 px wide), smaller ones at their own size.
  void fitImages();
  int headingTop(const QString& anchor) const;  // -1 if none

  QTextBrowser* text_ = nullptr;
  QString file_;
  QStringList sections_;
  QString current_;
};

// The main window's guide window: made on first use (a child window of `parent`, so
// it closes with it), loaded from findGuide(), shown and raised at `section` (empty:
// where it was). Returns it.
HelpBrowser* openUserGuide(QWidget* parent, const QString& section = QString());

}  // namespace cl::help
