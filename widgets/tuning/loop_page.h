// The Tuning dock's loop page: the exact discrete loop of the selected axis
// (core/frequency/loop.h) as Bode (L, with T and S on demand) and Nyquist
// diagrams, its margins, bandwidth, K_v and steady following error at the
// scenario's feed, and the step and ramp responses of the closed loop.
//
// Every document change asks for a new analysis; it runs on a worker thread,
// newest wins (an analysis still running when more edits arrive is followed by
// one of the latest scenario only), so a gain slider drag never waits for it.
#pragma once

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

#include "frequency/loop.h"
#include "sim/scenario.h"
#include "tuning/loop_response.h"

class QCheckBox;
class QLabel;
class QTabWidget;

namespace cl::gui {

class CurvePlot;
class SeriesPlot;

// What one analysis gives the page (computed off the GUI thread).
struct LoopData {
  quint64 generation = 0;
  int axis = 0;
  QString axisName;
  QString error;  // the core's message when the axis has no linear model
  freq::AxisAnalysis analysis;
  double feed = 0;  // mm/s
  std::vector<double> fHz, lDb, lDeg, tDb, tDeg, sDb, sDeg, lRe, lIm;
  tuning::TimeResponse step, ramp;
  double ms = 0;  // how long the analysis took
};

// The analysis of axis `axis` of `s` (never throws: errors go to LoopData::error).
LoopData analyseLoop(const Scenario& s, int axis, int points = 300);

class LoopPage : public QWidget {
  Q_OBJECT
 public:
  explicit LoopPage(QWidget* parent = nullptr);
  ~LoopPage() override;

  // A new scenario or axis to analyse (newest wins).
  void request(const Scenario& s, int axis);
  // No analysis running or waiting, and the shown one is of the last request.
  bool upToDate() const;
  // The analysis on screen (empty before the first).
  const std::optional<LoopData>& shown() const { return shown_; }

  // The readout values as shown, by name: phase_margin, gain_margin, crossover,
  // bandwidth, kv, following_error, stable.
  QString readoutText(const QString& name) const;
  QCheckBox* closedBox() const { return showT_; }
  QCheckBox* sensitivityBox() const { return showS_; }
  QTabWidget* plots() const { return tabs_; }
  CurvePlot* magnitudePlot() const { return mag_; }
  CurvePlot* phasePlot() const { return phase_; }
  CurvePlot* nyquistPlot() const { return nyquist_; }
  SeriesPlot* stepPlot() const { return step_; }
  SeriesPlot* rampPlot() const { return ramp_; }
  QLabel* messageLabel() const { return message_; }

 signals:
  void updated();

 private:
  void start();
  void finished();
  void show(const LoopData& d);
  void drawBode();

  QFutureWatcher<LoopData> watcher_;
  std::optional<Scenario> pending_;
  int pendingAxis_ = 0;
  quint64 requested_ = 0;
  std::optional<LoopData> shown_;

  QCheckBox* showT_ = nullptr;
  QCheckBox* showS_ = nullptr;
  QLabel* message_ = nullptr;
  std::vector<std::pair<QString, QLabel*>> readouts_;
  QTabWidget* tabs_ = nullptr;
  CurvePlot* mag_ = nullptr;
  CurvePlot* phase_ = nullptr;
  CurvePlot* nyquist_ = nullptr;
  SeriesPlot* step_ = nullptr;
  SeriesPlot* ramp_ = nullptr;
};

}  // namespace cl::gui
