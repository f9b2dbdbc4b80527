// File > Export plots…: which plot (the current one or all), the format (PNG,
// PDF, SVG), the size in pixels and the resolution, and the file name. With
// "all plots" every plot goes to NAME-<plot>.EXT beside the chosen name.
#pragma once

#include <QDialog>
#include <QString>
#include <QStringList>

#include <vector>

#include "plots/plot_widget.h"

class QComboBox;
class QLineEdit;
class QSpinBox;

namespace cl::gui {

struct ImageExportRequest {
  bool all = false;
  ImageExport image;
  QString file;
};

class ImageExportDialog : public QDialog {
  Q_OBJECT
 public:
  ImageExportDialog(const QString& currentPlot, const QString& suggestedFile, QWidget* parent = nullptr);
  ImageExportRequest request() const;
  void setRequest(const ImageExportRequest& r);

 private:
  void browse();
  void formatChanged();

  QComboBox* scope_ = nullptr;
  QComboBox* format_ = nullptr;
  QSpinBox* width_ = nullptr;
  QSpinBox* height_ = nullptr;
  QSpinBox* dpi_ = nullptr;
  QLineEdit* file_ = nullptr;
};

// The file of each plot for a request: the file itself for one plot, NAME-slug.EXT for all.
QString plotFileName(const QString& file, const QString& plotTitle, bool all, ImageFormat f);
// Writes the plots; returns the files written, or an empty list with *error set.
QStringList exportPlots(const std::vector<PlotWidget*>& plots, PlotWidget* current, const ImageExportRequest& r,
                        QString* error);
QString extensionFor(ImageFormat f);
ImageFormat formatForFile(const QString& file, ImageFormat fallback);

}  // namespace cl::gui
