#include "export/image_export_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>

namespace cl::gui {

QString extensionFor(ImageFormat f) {
  switch (f) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Pdf: return "pdf";
    case ImageFormat::Svg: return "svg";
  }
  return "png";
}

ImageFormat formatForFile(const QString& file, ImageFormat fallback) {
  const QString ext = QFileInfo(file).suffix().toLower();
  if (ext == "png") return ImageFormat::Png;
  if (ext == "pdf") return ImageFormat::Pdf;
  if (ext == "svg") return ImageFormat::Svg;
  return fallback;
}

QString plotFileName(const QString& file, const QString& plotTitle, bool all, ImageFormat f) {
  QFileInfo fi(file);
  QString base = fi.suffix().isEmpty() ? fi.filePath() : fi.path() + "/" + fi.completeBaseName();
  if (!all) return base + "." + extensionFor(f);
  QString slug = plotTitle.toLower();
  slug.replace(QRegularExpression("[^a-z0-9]+"), "-");
  slug.remove(QRegularExpression("^-+|-+$"));
  return base + "-" + slug + "." + extensionFor(f);
}

QStringList exportPlots(const std::vector<PlotWidget*>& plots, PlotWidget* current, const ImageExportRequest& r,
                        QString* error) {
  QStringList written;
  std::vector<PlotWidget*> which = r.all ? plots : std::vector<PlotWidget*>{current};
  for (PlotWidget* p : which) {
    if (!p) continue;
    const QString f = plotFileName(r.file, p->title(), r.all, r.image.format);
    QString err;
    if (!p->exportTo(f, r.image, &err)) {
      if (error) *error = err;
      return {};
    }
    written << f;
  }
  if (written.isEmpty() && error) *error = "no plot to export";
  return written;
}

ImageExportDialog::ImageExportDialog(const QString& currentPlot, const QString& suggestedFile, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle("Export plots");
  auto* form = new QFormLayout(this);
  scope_ = new QComboBox(this);
  scope_->addItem("Current plot (" + currentPlot + ")");
  scope_->addItem("All plots (one file each)");
  form->addRow("Plots", scope_);
  format_ = new QComboBox(this);
  format_->addItem("PNG image", static_cast<int>(ImageFormat::Png));
  format_->addItem("PDF document (vector)", static_cast<int>(ImageFormat::Pdf));
  format_->addItem("SVG drawing (vector)", static_cast<int>(ImageFormat::Svg));
  form->addRow("Format", format_);
  auto* size = new QWidget(this);
  auto* sh = new QHBoxLayout(size);
  sh->setContentsMargins(0, 0, 0, 0);
  width_ = new QSpinBox(size);
  height_ = new QSpinBox(size);
  for (QSpinBox* s : {width_, height_}) {
    s->setRange(16, 20000);
    s->setSuffix(" px");
  }
  width_->setValue(1200);
  height_->setValue(800);
  sh->addWidget(width_);
  sh->addWidget(new QLabel("×", size));
  sh->addWidget(height_);
  form->addRow("Size", size);
  dpi_ = new QSpinBox(this);
  dpi_->setRange(24, 2400);
  dpi_->setValue(144);
  dpi_->setSuffix(" dpi");
  dpi_->setToolTip("PNG: pixels are scaled by dpi / 96 and the file records the resolution; SVG: resolution");
  form->addRow("Resolution", dpi_);
  auto* fileRow = new QWidget(this);
  auto* fh = new QHBoxLayout(fileRow);
  fh->setContentsMargins(0, 0, 0, 0);
  file_ = new QLineEdit(suggestedFile, fileRow);
  file_->setMinimumWidth(320);
  auto* browse = new QPushButton("Browse…", fileRow);
  fh->addWidget(file_, 1);
  fh->addWidget(browse);
  form->addRow("File", fileRow);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText("Export");
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(browse, &QPushButton::clicked, this, &ImageExportDialog::browse);
  connect(format_, &QComboBox::currentIndexChanged, this, &ImageExportDialog::formatChanged);
}

void ImageExportDialog::formatChanged() {
  const auto f = static_cast<ImageFormat>(format_->currentData().toInt());
  dpi_->setEnabled(f != ImageFormat::Pdf);
  if (!file_->text().isEmpty()) file_->setText(plotFileName(file_->text(), QString(), false, f));
}

void ImageExportDialog::browse() {
  const auto f = static_cast<ImageFormat>(format_->currentData().toInt());
  const QString ext = extensionFor(f);
  const QString name = QFileDialog::getSaveFileName(this, "Export to", file_->text(),
                                                    QString("%1 (*.%2)").arg(ext.toUpper(), ext));
  if (!name.isEmpty()) file_->setText(plotFileName(name, QString(), false, f));
}

ImageExportRequest ImageExportDialog::request() const {
  ImageExportRequest r;
  r.all = scope_->currentIndex() == 1;
  r.image.format = static_cast<ImageFormat>(format_->currentData().toInt());
  r.image.width = width_->value();
  r.image.height = height_->value();
  r.image.dpi = dpi_->value();
  r.file = file_->text();
  return r;
}

void ImageExportDialog::setRequest(const ImageExportRequest& r) {
  scope_->setCurrentIndex(r.all ? 1 : 0);
  format_->setCurrentIndex(format_->findData(static_cast<int>(r.image.format)));
  width_->setValue(r.image.width);
  height_->setValue(r.image.height);
  dpi_->setValue(r.image.dpi);
  file_->setText(r.file);
}

}  // namespace cl::gui
