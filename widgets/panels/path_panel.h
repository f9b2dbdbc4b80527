// The Path dock: path type and its parameters, paths from files (G-code, DXF,
// CSV), the drawing mode, and the feed.
#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace cl::gui {

class DrawModel;
class DrawTool;
class ModelPicker;
class ParamForm;
class ScenarioDocument;

class PathPanel : public QWidget {
  Q_OBJECT
 public:
  PathPanel(ScenarioDocument* doc, DrawModel* draw, DrawTool* tool, QWidget* parent = nullptr);
  void sync();
  // Sets the path to a file of kind gcode / dxf / csv, chosen from its extension.
  // Returns false (and says why in *error) for an unknown extension.
  bool usePathFile(const QString& file, QString* error = nullptr);
  QPushButton* drawButton() const { return drawBtn_; }

 signals:
  void status(const QString& message);

 private:
  void chooseFile(const QString& type);

  ScenarioDocument* doc_;
  DrawModel* draw_;
  DrawTool* tool_;
  ModelPicker* picker_ = nullptr;
  ParamForm* feed_ = nullptr;
  QPushButton* drawBtn_ = nullptr;
  QComboBox* drawKind_ = nullptr;
  QCheckBox* snap_ = nullptr;
  QDoubleSpinBox* grid_ = nullptr;
  QLabel* drawHelp_ = nullptr;
};

// "gcode", "dxf" or "csv" for a path file name; empty if none fits. These three
// come from the importer table (io::pathFormats), as the CLI's do.
QString pathTypeForFile(const QString& file);
// A file-dialog filter of one path type's formats, or of all when `type` is empty.
QString pathFileFilter(const QString& type = QString());
// "G-code (.ngc, .nc, ...), DXF drawing (.dxf), CSV points (.csv, .txt)".
QString pathExtensionsText();

}  // namespace cl::gui
