#include "help/help_browser.h"

#include <QAbstractTextDocumentLayout>
#include <QCoreApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImageReader>
#include <QEvent>
#include <QTextFragment>
#include <QTextImageFormat>
#include <QScrollBar>
#include <QStyle>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QVBoxLayout>

#include <algorithm>

namespace cl::help {

QString slugOf(const QString& heading) {
  QString out;
  for (const QChar c : heading.trimmed().toLower()) {
    if (c.isLetterOrNumber() || c == '-' || c == '_') {
      out += c;
    } else if (c.isSpace()) {
      out += '-';
    }
  }
  return out;
}

QStringList guideCandidates() {
  QStringList c;
  const QString env = qEnvironmentVariable("CONTOURLAB_GUIDE");
  if (!env.isEmpty()) c << env;
  const QString app = QCoreApplication::applicationDirPath();
  c << app + "/../share/contourlab/help/user-guide.md"  // installed: bin/ and share/
    << app + "/../../../docs/user-guide.md";             // build tree: BUILD/app/gui
#ifdef CONTOURLAB_SOURCE_DIR
  c << QString(CONTOURLAB_SOURCE_DIR) + "/docs/user-guide.md";
#endif
  return c;
}

QString findGuide() {
  for (const QString& f : guideCandidates())
    if (QFileInfo(f).isFile()) return QFileInfo(f).canonicalFilePath();
  return QString();
}

HelpBrowser::HelpBrowser(QWidget* parent) : QWidget(parent, Qt::Window) {
  setObjectName("helpBrowser");
  setWindowTitle("ContourLab user guide");
  text_ = new QTextBrowser(this);
  text_->setObjectName("helpText");
  // Links are followed here: "#section" inside the guide, other files and web
  // addresses by the desktop.
  text_->setOpenLinks(false);
  connect(text_, &QTextBrowser::anchorClicked, this, [this](const QUrl& url) {
    if (url.scheme().isEmpty() && url.path().isEmpty() && url.hasFragment()) {
      showSection(url.fragment());
      return;
    }
    const QUrl abs = url.isRelative() ? QUrl::fromLocalFile(QFileInfo(file_).absolutePath() + "/" + url.path()) : url;
    QDesktopServices::openUrl(abs);
  });
  text_->viewport()->installEventFilter(this);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(text_);
  resize(820, 720);
}

bool HelpBrowser::load(const QString& file) {
  file_ = file;
  sections_.clear();
  current_.clear();
  QFile f(file);
  if (file.isEmpty() || !f.open(QIODevice::ReadOnly)) {
    text_->setMarkdown("# The user guide was not found\n\nContourLab looked for `user-guide.md` in:\n\n- " +
                       guideCandidates().join("\n- ") +
                       "\n\nSet `CONTOURLAB_GUIDE` to the file, or read `docs/user-guide.md` of the sources.");
    return false;
  }
  // Pictures are named relative to the guide's folder (images/...).
  text_->setSearchPaths({QFileInfo(file).absolutePath()});
  text_->setMarkdown(QString::fromUtf8(f.readAll()));
  addHeadingAnchors();
  fitImages();
  return true;
}

bool HelpBrowser::eventFilter(QObject* o, QEvent* e) {
  if (o == text_->viewport() && e->type() == QEvent::Resize) fitImages();
  return QWidget::eventFilter(o, e);
}

void HelpBrowser::fitImages() {
  if (file_.isEmpty()) return;
  const QString dir = QFileInfo(file_).absolutePath();
  // Room for a vertical scroll bar too, so showing one does not make the picture too wide.
  const int avail = std::max(100, text_->viewport()->width() - 2 * static_cast<int>(text_->document()->documentMargin()) -
                                      style()->pixelMetric(QStyle::PM_ScrollBarExtent) - 4);
  QTextDocument* doc = text_->document();
  for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) {
    for (auto it = b.begin(); !it.atEnd(); ++it) {
      const QTextFragment frag = it.fragment();
      if (!frag.charFormat().isImageFormat()) continue;
      QTextImageFormat img = frag.charFormat().toImageFormat();
      const QSize natural = QImageReader(QDir(dir).filePath(img.name())).size();
      if (!natural.isValid()) continue;
      const int w = std::min(natural.width(), avail);
      if (static_cast<int>(img.width()) == w) continue;
      img.setWidth(w);
      img.setHeight(static_cast<double>(natural.height()) * w / natural.width());
      QTextCursor c(doc);
      c.setPosition(frag.position());
      c.setPosition(frag.position() + frag.length(), QTextCursor::KeepAnchor);
      c.setCharFormat(img);
    }
  }
}

void HelpBrowser::addHeadingAnchors() {
  QTextDocument* doc = text_->document();
  for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) {
    if (b.blockFormat().headingLevel() <= 0) continue;
    const QString slug = slugOf(b.text());
    if (slug.isEmpty()) continue;
    sections_ << slug;
    QTextCursor c(b);
    c.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
    QTextCharFormat f;
    f.setAnchor(true);
    f.setAnchorNames({slug});
    c.mergeCharFormat(f);
  }
}

int HelpBrowser::headingTop(const QString& anchor) const {
  QTextDocument* doc = text_->document();
  for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) {
    if (b.blockFormat().headingLevel() > 0 && slugOf(b.text()) == anchor)
      return static_cast<int>(doc->documentLayout()->blockBoundingRect(b).top());
  }
  return -1;
}

bool HelpBrowser::showSection(const QString& anchor) {
  if (!sections_.contains(anchor)) return false;
  current_ = anchor;
  text_->scrollToAnchor(anchor);
  return true;
}

bool HelpBrowser::isSectionVisible(const QString& anchor) const {
  const int top = headingTop(anchor);
  if (top < 0) return false;
  const int y = text_->verticalScrollBar()->value();
  return top >= y && top < y + text_->viewport()->height();
}

HelpBrowser* openUserGuide(QWidget* parent, const QString& section) {
  auto* b = parent ? parent->findChild<HelpBrowser*>("helpBrowser", Qt::FindDirectChildrenOnly) : nullptr;
  if (!b) {
    b = new HelpBrowser(parent);
    b->load(findGuide());
  }
  b->show();
  b->raise();
  b->activateWindow();
  if (!section.isEmpty()) b->showSection(section);
  return b;
}

}  // namespace cl::help
