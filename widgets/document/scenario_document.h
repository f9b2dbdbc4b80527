// The scenario being edited: plain data (core/sim/scenario.h), the file it came
// from, and the undo stack every edit goes through. Panels call the edit
// functions; the main window runs the scenario whenever changed() fires.
#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "document/targets.h"
#include "geometry/curve.h"
#include "io/scenario_io.h"

namespace cl::gui {

class ScenarioDocument : public QObject {
  Q_OBJECT
 public:
  explicit ScenarioDocument(QObject* parent = nullptr);

  const Scenario& scenario() const { return s_; }
  // The path built when the file was read, while the path is unchanged since.
  std::shared_ptr<const geo::Curve> pathHint() const;
  QUndoStack* undoStack() { return &undo_; }
  QString fileName() const { return file_; }
  bool isModified() const { return !undo_.isClean(); }

  // A new document (file read, preset, drop). The first load of a document starts
  // its history; a later one is one undo step (undo brings back the scenario,
  // file name and edits it replaced) and the new file is the clean state.
  void load(io::LoadedScenario ls, const QString& file);
  void markSaved(const QString& file);

  // Edits; each is one undo step, and consecutive edits of one key merge.
  void setNumber(const Target& t, const std::string& key, double v);
  void setText(const Target& t, const std::string& key, const std::string& v);
  void clearKey(const Target& t, const std::string& key);
  // A model of another type, with that type's defaults.
  void setModelType(const Target& t, const std::string& type);
  void setCompareEstimators(const std::vector<std::string>& names);
  void setPath(const Json& path, const QString& what);
  // 2 (X, Y) or 3 (X, Y, Z); a new Z axis copies the Y axis.
  void setAxisCount(int n);
  // Any other edit: `change` is applied to a copy; nothing happens if it changes nothing.
  void edit(const QString& text, const std::function<void(Scenario&)>& change, const QString& mergeKey = {});

  // For undo commands: replace the scenario (or only its path) without an undo step.
  void replace(const Scenario& s);
  void replacePath(const Json& path);

  // Everything a load replaces, for the load's undo step.
  struct State {
    Scenario scenario;
    QString file;
    Json hintJson;
    std::shared_ptr<const geo::Curve> hint;
  };
  State state() const { return {s_, file_, hintJson_, hint_}; }
  void restore(const State& st);

 signals:
  void changed();
  void documentReset();
  void fileNameChanged(const QString& file);

 private:
  Scenario s_;
  QString file_;
  Json hintJson_;
  std::shared_ptr<const geo::Curve> hint_;
  QUndoStack undo_;
  bool loaded_ = false;
};

// "X-axis proportional gain 5 → 7": an undo text people read (QUndoStack puts
// "Undo " in front). Numbers in the C locale, at most 6 significant digits.
QString numberText(double v);
QString changeText(const QString& what, const QString& from, const QString& to);

// A path object of `type` to start from when the user switches types: the
// type's defaults plus geometry that fits where the current path lies.
Json starterPath(const std::string& type, const Json& current);
// Path key values are JSON; the form edits them as text. Numbers, arrays and
// objects are parsed; anything else is kept as a string (file names, programs).
Json pathValueFromText(const std::string& text);
std::string pathValueToText(const Json& v);

}  // namespace cl::gui
