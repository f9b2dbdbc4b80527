#include "panels/path_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "document/scenario_document.h"
#include "draw/draw_model.h"
#include "draw/draw_tool.h"
#include "geometry/path_json.h"
#include "panels/binding.h"
#include "panels/compact.h"
#include "panels/model_picker.h"
#include "panels/param_form.h"
#include "gcode/path_import.h"
#include "util/number_format.h"
#include "sim/scenario.h"

namespace cl::gui {

QString pathTypeForFile(const QString& file) {
  // The importer table (core/gcode/path_import.h) decides, as in the CLI.
  return QString::fromUtf8(io::pathTypeForFile(file.toStdString()));
}

QString pathFileFilter(const QString& type) { return QString::fromStdString(io::pathFileFilter(type.toStdString())); }

QString pathExtensionsText() {
  QStringList parts;
  for (const io::PathFormat& f : io::pathFormats()) {
    QStringList ext;
    for (std::string_view e : f.extensions) ext << "." + QString::fromUtf8(e);
    parts << QString::fromUtf8(f.label) + " (" + ext.join(", ") + ")";
  }
  return parts.join(", ");
}

PathPanel::PathPanel(ScenarioDocument* doc, DrawModel* draw, DrawTool* tool, QWidget* parent)
    : QWidget(parent), doc_(doc), draw_(draw), tool_(tool) {
  useNumericLocale(this);
  auto* lay = new QVBoxLayout(this);
  compactMargins(lay);

  auto* pathBox = new QGroupBox("Path", this);
  auto* pl = new QVBoxLayout(pathBox);
  compactMargins(pl);
  picker_ = new ModelPicker(pathTypeDescs(), QString(), pathBox);
  picker_->setChoiceToolTip("The kind of path the tool follows: a geometric curve, a circular (ballbar) test, "
                            "or a path from a file");
  pl->addWidget(picker_);
  auto* load = new QPushButton("Load G-code / DXF / CSV…", pathBox);
  load->setToolTip("Use a path from a file: " + pathExtensionsText());
  pl->addWidget(load);
  lay->addWidget(pathBox);

  const Target pathT{Block::Path, 0};
  connect(picker_, &ModelPicker::typeChosen, this, [this, pathT](const QString& type) {
    if (type == "gcode" || type == "dxf" || type == "csv") {
      chooseFile(type);
      sync();  // back to the current type if the dialog was cancelled
      return;
    }
    doc_->setModelType(pathT, type.toStdString());
  });
  connect(picker_, &ModelPicker::numberEdited, doc_,
          [this, pathT](const QString& k, double v) { doc_->setNumber(pathT, k.toStdString(), v); });
  connect(picker_, &ModelPicker::textEdited, doc_, [this, pathT](const QString& k, const QString& v) {
    doc_->setText(pathT, k.toStdString(), v.toStdString());
  });
  connect(picker_, &ModelPicker::cleared, doc_,
          [this, pathT](const QString& k) { doc_->clearKey(pathT, k.toStdString()); });
  connect(load, &QPushButton::clicked, this, [this]() { chooseFile(QString()); });

  auto* drawBox = new QGroupBox("Draw", this);
  auto* dl = new QFormLayout(drawBox);
  compactMargins(dl);
  drawBtn_ = new QPushButton("Draw in the XY plot", drawBox);
  drawBtn_->setCheckable(true);
  drawBtn_->setToolTip("Click to add control points, drag to move them, right-click (or Delete) to remove; "
                       "Shift+click inserts into the nearest segment. Ctrl+Z undoes.");
  dl->addRow(drawBtn_);
  drawKind_ = new QComboBox(drawBox);
  shrinkableCombo(drawKind_, 8);
  drawKind_->addItem("Polyline", "polyline");
  drawKind_->addItem("Bezier", "bezier");
  drawKind_->addItem("B-spline (cubic)", "bspline");
  drawKind_->setToolTip("What the drawn control points make: straight segments through them, one Bezier "
                        "curve with them as its control polygon, or a cubic B-spline");
  dl->addRow("Curve", drawKind_);
  auto* snapRow = new QWidget(drawBox);
  auto* sh = new QHBoxLayout(snapRow);
  sh->setContentsMargins(0, 0, 0, 0);
  snap_ = new QCheckBox("Snap to grid", snapRow);
  snap_->setChecked(true);
  snap_->setToolTip("Place clicked and dragged points on the grid (spacing at the right)");
  grid_ = new QDoubleSpinBox(snapRow);
  grid_->setRange(0.001, 1000);
  grid_->setDecimals(3);
  grid_->setValue(1.0);
  grid_->setSuffix(" mm");
  grid_->setToolTip("Grid spacing for snapping drawn points, mm");
  sh->addWidget(snap_);
  sh->addWidget(grid_, 1);
  dl->addRow(snapRow);
  auto* newBtn = new QPushButton("New drawing", drawBox);
  newBtn->setToolTip("Start again from no points (the current path stays until the new one has two)");
  dl->addRow(newBtn);
  drawHelp_ = new QLabel(drawBox);
  drawHelp_->setWordWrap(true);
  dl->addRow(drawHelp_);
  lay->addWidget(drawBox);

  connect(drawBtn_, &QPushButton::toggled, this, [this](bool on) {
    tool_->setActive(on);
    drawHelp_->setText(on ? "Click in the XY plot to add points." : QString());
  });
  connect(drawKind_, &QComboBox::currentIndexChanged, this,
          [this](int i) { draw_->setKind(drawKind_->itemData(i).toString()); });
  connect(snap_, &QCheckBox::toggled, this, [this](bool on) { tool_->setSnap(on); });
  connect(grid_, &QDoubleSpinBox::valueChanged, this, [this](double g) { tool_->setGrid(g); });
  connect(newBtn, &QPushButton::clicked, this, [this]() {
    draw_->startNew();
    drawBtn_->setChecked(true);
  });
  connect(draw_, &DrawModel::pointsChanged, this, [this]() {
    const QSignalBlocker b(drawKind_);
    drawKind_->setCurrentIndex(drawKind_->findData(draw_->kind()));
    if (tool_->active())
      drawHelp_->setText(QString("%1 control point(s)%2")
                             .arg(draw_->points().size())
                             .arg(draw_->complete() ? QString() : QString(": add at least 2")));
  });

  feed_ = addBoundForm(lay, this, "Feed", feedDesc(), doc_, Target{Block::Feed, 0});
  lay->addStretch(1);
}

void PathPanel::sync() {
  const Scenario& s = doc_->scenario();
  const std::string type = s.path.is_object() ? s.path.value("type", std::string()) : std::string();
  picker_->setConfig(type, pathValues(s.path));
  feed_->setValues(s.feed);
}

bool PathPanel::usePathFile(const QString& file, QString* error) {
  const QString type = pathTypeForFile(file);
  if (type.isEmpty()) {
    if (error) *error = "not a path file (" + pathExtensionsText() + "): " + file;
    return false;
  }
  // Relative to the scenario's folder when it is inside it, so saved scenarios move with their files.
  const QString base = QString::fromStdString(doc_->scenario().baseDir);
  QString name = QFileInfo(file).absoluteFilePath();
  if (!base.isEmpty()) {
    const QString rel = QDir(base).relativeFilePath(name);
    if (!rel.startsWith("..")) name = rel;
  }
  Json p = {{"type", type.toStdString()}, {"file", name.toStdString()}};
  doc_->setPath(p, "Use " + QFileInfo(file).fileName());
  return true;
}

void PathPanel::chooseFile(const QString& type) {
  // One format when the path type asks for it, else all of them.
  const bool known = !pathFileFilter(type).startsWith("All files");
  const QString filter = pathFileFilter(known ? type : QString());
  const QString f = QFileDialog::getOpenFileName(this, "Path from a file",
                                                 QString::fromStdString(doc_->scenario().baseDir), filter);
  if (f.isEmpty()) return;
  QString err;
  if (!usePathFile(f, &err)) emit status(err);
}

}  // namespace cl::gui
