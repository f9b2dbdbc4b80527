#include "capture/identify_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMetaObject>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStringList>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>
#include <exception>

#include "document/scenario_document.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

QString num(double v) { return std::isfinite(v) ? formatReadout(v, 6) : QString("—"); }

}  // namespace

int applyIdentification(ScenarioDocument* doc, const capture::Identification& id, const QString& family) {
  QStringList names;
  for (const capture::AxisFit& f : id.axes)
    for (const AxisSpec& a : doc->scenario().axes)
      if (a.name == f.axis) names << QString::fromStdString(f.axis).toUpper();
  if (names.isEmpty()) return 0;
  // One edit, so one undo step however many axes it writes.
  doc->edit(QString("Apply identified %1 plants (%2)").arg(family, names.join(", ")), [&id](Scenario& s) {
    for (const capture::AxisFit& f : id.axes)
      for (AxisSpec& a : s.axes) {
        if (a.name != f.axis) continue;
        if (a.plant.type == f.plant.type) {
          // Same family: the fitted keys replace the scenario's, its other keys
          // (saturation, friction the fit kept fixed) stay as the user set them.
          for (std::size_t i = 0; i < f.keys.size(); ++i) a.plant.values.set(f.keys[i], f.params[i]);
        } else {
          a.plant = f.plant;
        }
      }
  });
  return static_cast<int>(names.size());
}

IdentifyDialog::IdentifyDialog(std::shared_ptr<const capture::LoadedCapture> capture, ScenarioDocument* doc,
                               QWidget* parent)
    : QDialog(parent), doc_(doc) {
  setWindowTitle("Identify the axes from the capture");
  auto* lay = new QVBoxLayout(this);
  source_ = new QLabel(this);
  source_->setWordWrap(true);
  lay->addWidget(source_);
  auto* form = new QFormLayout();
  family_ = new QComboBox(this);
  family_->addItem("type 1 (velocity loop: τ, K)", "type1");
  family_->addItem("second order (J, B)", "second_order");
  family_->addItem("mass with friction (m, B, f_c, f_s, α; seed 000 eq 19)", "mass_friction");
  family_->setToolTip("The plant model fitted to every axis (docs/captures.md)");
  form->addRow("Plant family", family_);
  deadTime_ = new QSpinBox(this);
  deadTime_->setRange(0, 50);
  deadTime_->setSuffix(" samples");
  deadTime_->setToolTip("Also fit a dead time of 0 ... N whole samples on the input (0: none)");
  form->addRow("Dead time up to", deadTime_);
  lay->addLayout(form);
  auto* runRow = new QHBoxLayout();
  run_ = new QPushButton("Identify", this);
  run_->setDefault(true);
  cancelButton_ = new QPushButton("Cancel", this);
  cancelButton_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  runRow->addWidget(run_);
  runRow->addWidget(progress_, 1);
  runRow->addWidget(cancelButton_);
  lay->addLayout(runRow);
  status_ = new QLabel("Choose a plant family and press Identify.", this);
  status_->setWordWrap(true);
  lay->addWidget(status_);
  table_ = new QTableWidget(0, 5, this);
  table_->setHorizontalHeaderLabels({"axis", "parameter", "value", "std. error", "NRMSE"});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setMinimumHeight(180);
  lay->addWidget(table_, 1);
  verdict_ = new QLabel(this);
  verdict_->setWordWrap(true);
  verdict_->setStyleSheet("QLabel { color: #b00020; }");
  verdict_->hide();
  lay->addWidget(verdict_);
  auto* buttons = new QDialogButtonBox(this);
  apply_ = buttons->addButton("Apply to Machine", QDialogButtonBox::ApplyRole);
  apply_->setToolTip("Write the fitted plants into the scenario's axes (Machine dock): one undo step");
  apply_->setEnabled(false);
  open_ = buttons->addButton("Open as scenario", QDialogButtonBox::ActionRole);
  open_->setToolTip("Make the identified model the scenario: the capture's path, feed and controllers with the "
                    "fitted plants (identified.json of contourlab-cli identify); its run overlays the capture");
  open_->setEnabled(false);
  buttons->addButton(QDialogButtonBox::Close);
  lay->addWidget(buttons);
  connect(run_, &QPushButton::clicked, this, &IdentifyDialog::start);
  connect(cancelButton_, &QPushButton::clicked, this, &IdentifyDialog::cancel);
  connect(apply_, &QPushButton::clicked, this, [this]() { apply(); });
  connect(open_, &QPushButton::clicked, this, [this]() { openAsScenario(); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  resize(620, 480);
  setCapture(std::move(capture));
}

IdentifyDialog::~IdentifyDialog() {
  if (thread_) {
    cancel_->store(true);
    thread_->wait();
    delete thread_;
  }
}

void IdentifyDialog::setCapture(std::shared_ptr<const capture::LoadedCapture> capture) {
  if (busy()) cancel();
  capture_ = std::move(capture);
  result_.reset();
  table_->setRowCount(0);
  verdict_->hide();
  apply_->setEnabled(false);
  open_->setEnabled(false);
  if (!capture_) {
    source_->setText("No capture is shown: File > Open capture… first.");
    run_->setEnabled(false);
    return;
  }
  const auto& d = capture_->data;
  source_->setText(QString("Capture <b>%1</b>: %2 samples, %3 axes, %4 — %5.")
                       .arg(QString::fromStdString(capture_->name).toHtmlEscaped())
                       .arg(d.size())
                       .arg(d.naxes)
                       .arg(d.hasU ? "drive input recorded (open-loop fit)"
                                   : capture_->axes.empty() ? "no drive input and no controllers (cannot be fitted)"
                                                            : "no drive input: closed-loop fit through its controllers")
                       .arg(QFileInfo(QString::fromStdString(capture_->fileName)).fileName()));
  run_->setEnabled(true);
}

void IdentifyDialog::setBusy(bool on) {
  run_->setEnabled(!on && capture_);
  family_->setEnabled(!on);
  deadTime_->setEnabled(!on);
  cancelButton_->setEnabled(on);
  if (on) {
    apply_->setEnabled(false);
    open_->setEnabled(false);
  }
}

void IdentifyDialog::start() {
  if (busy() || !capture_) return;
  capture::IdentifyOptions opt;
  opt.family = family_->currentData().toString().toStdString();
  opt.maxDeadTimeSamples = deadTime_->value();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto progress = std::make_shared<std::atomic<int>>(0);
  opt.cancel = cancel_.get();
  opt.progress = [progress](double f) { progress->store(static_cast<int>(f * 1000)); };
  result_.reset();
  resultFamily_ = family_->currentData().toString();
  table_->setRowCount(0);
  verdict_->hide();
  progress_->setValue(0);
  status_->setText("Identifying " + family_->currentText() + " …");
  setBusy(true);
  // The worker's progress is polled: a signal per evaluation would flood the GUI.
  auto* poll = new QTimer(this);
  poll->setInterval(50);
  connect(poll, &QTimer::timeout, this, [this, progress]() { progress_->setValue(progress->load()); });
  poll->start();
  auto cap = capture_;
  auto cancelFlag = cancel_;
  thread_ = QThread::create([this, cap, opt, cancelFlag]() {
    QElapsedTimer clock;
    clock.start();
    std::shared_ptr<capture::Identification> id;
    QString error;
    bool cancelled = false;
    try {
      id = std::make_shared<capture::Identification>(capture::identify(*cap, opt));
    } catch (const Cancelled&) {
      cancelled = true;
    } catch (const InputError& e) {
      error = QString::fromStdString(e.formatted());
    } catch (const std::exception& e) {
      error = "error: identify: " + QString::fromUtf8(e.what());
    }
    const double ms = static_cast<double>(clock.elapsed());
    QMetaObject::invokeMethod(
        this, [this, cap, id, error, cancelled, ms]() { onDone(cap, id, error, cancelled, ms); },
        Qt::QueuedConnection);
  });
  connect(thread_, &QThread::finished, poll, &QObject::deleteLater);
  thread_->start();
}

void IdentifyDialog::cancel() {
  if (!cancel_ || !thread_) return;
  cancel_->store(true);
  status_->setText("Cancelling …");
}

void IdentifyDialog::onDone(const std::shared_ptr<const capture::LoadedCapture>& of,
                            const std::shared_ptr<capture::Identification>& id, const QString& error,
                            bool cancelled, double ms) {
  if (thread_) {
    thread_->wait();
    delete thread_;
    thread_ = nullptr;
  }
  setBusy(false);
  // Another capture was opened meanwhile: this fit is of the old one.
  if (of != capture_) cancelled = true;
  if (cancelled) {
    progress_->setValue(0);
    status_->setText("Cancelled: nothing was identified.");
    emit finished(false);
    return;
  }
  if (!id) {
    status_->setText(error);
    emit finished(false);
    return;
  }
  progress_->setValue(1000);
  result_ = id;
  showResult();
  status_->setText(QString("%1 in %2 ms: %3.")
                       .arg(id->converged() ? "Converged" : "Did NOT converge (best fit shown)")
                       .arg(ms, 0, 'f', 0)
                       .arg(resultFamily_));
  emit finished(true);
}

void IdentifyDialog::showResult() {
  const capture::Identification& id = *result_;
  int rows = 0;
  for (const auto& f : id.axes) rows += static_cast<int>(f.keys.size()) + (f.deadTimeSamples > 0 ? 1 : 0);
  table_->setRowCount(rows);
  int r = 0;
  QStringList poor;
  auto cell = [this](int row, int col, const QString& text) { table_->setItem(row, col, new QTableWidgetItem(text)); };
  for (const auto& f : id.axes) {
    for (std::size_t i = 0; i < f.keys.size(); ++i, ++r) {
      cell(r, 0, i == 0 ? QString::fromStdString(f.axis).toUpper() + (f.openLoop ? " (open loop)" : " (closed loop)")
                        : QString());
      cell(r, 1, QString::fromStdString(f.keys[i]));
      cell(r, 2, num(f.params[i]));
      cell(r, 3, num(f.stdErr[i]));
      cell(r, 4, i == 0 ? num(f.nrmse) : QString());
    }
    if (f.deadTimeSamples > 0) {
      cell(r, 1, "dead time");
      cell(r, 2, QString("%1 s (%2 samples)").arg(num(f.deadTimeS)).arg(f.deadTimeSamples));
      ++r;
    }
    if (f.nrmse > capture::Identification::kPoorNrmse) poor << QString::fromStdString(f.axis).toUpper();
  }
  table_->resizeColumnsToContents();
  // The core's own verdict, as the CLI prints it.
  if (!poor.isEmpty() || !id.converged()) {
    QString text, axis;
    for (const QString& line : QString::fromStdString(capture::identifyReport(id)).split('\n')) {
      if (line.startsWith("axis ")) axis = line.mid(5, 1).toUpper();
      if (line.contains("DID NOT CONVERGE")) text += axis + ": the fit did not converge (best fit shown)\n";
      // The CLI's wording, with the dialog's name for the family choice.
      if (line.contains("POOR FIT"))
        text += axis + ": " + line.trimmed().replace("try another --plant", "try another plant family") + "\n";
    }
    if (text.isEmpty())
      text = QString("POOR FIT on %1: NRMSE above %2, this plant family does not explain the recording")
                 .arg(poor.join(", "))
                 .arg(capture::Identification::kPoorNrmse);
    verdict_->setText(text.trimmed());
    verdict_->show();
  }
  apply_->setEnabled(doc_ != nullptr);
  open_->setEnabled(true);
}

QString IdentifyDialog::statusText() const { return status_->text(); }

QString IdentifyDialog::verdictText() const { return verdict_->isHidden() ? QString() : verdict_->text(); }

bool IdentifyDialog::openAsScenario() {
  if (!result_ || !capture_) return false;
  const Json j = capture::identifiedScenarioJson(*capture_, *result_);
  const QString base = QString::fromStdString(capture_->baseDir.empty() ? std::string(".") : capture_->baseDir);
  status_->setText(capture_->axes.empty()
                       ? "The capture names no controllers (\"axes\"): the identified scenario runs the default "
                         "PID, so its overlay shows the model with that controller, not the machine's."
                       : "Opened the identified scenario: its run overlays the capture.");
  emit scenarioRequested(QString::fromStdString(j.dump(2)), base + "/(identified).json");
  return true;
}

bool IdentifyDialog::apply() {
  if (!result_ || !doc_) return false;
  const int n = applyIdentification(doc_, *result_, resultFamily_);
  if (n == 0) {
    status_->setText("The scenario has none of the capture's axes: nothing applied.");
    return false;
  }
  status_->setText(QString("Applied to %1 axes of the scenario (Edit > Undo takes it back).").arg(n));
  emit applied(n);
  return true;
}

}  // namespace cl::gui
