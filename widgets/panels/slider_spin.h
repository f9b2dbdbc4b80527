// A number editor for one real parameter: a spin box, and for tunable parameters
// a slider beside it (log scale for gains), kept in step both ways.
#pragma once

#include <QDoubleSpinBox>
#include <QWidget>

class QSlider;

namespace cl {
struct ParamDesc;
}

namespace cl::gui {

// Maps slider positions 0 ... kSteps onto a parameter range. Log scale (gains):
// the range is centred on the current value, from value / span to value * span
// (issue 17.13: x0.1 ... x10 normally, a few per cent with Shift held), clipped
// to the parameter's bounds; position 0 is exactly 0 when the parameter may be 0
// (a gain switched off), the other positions are spread evenly in log10. The
// slider re-centres on the new value when the handle is let go, so repeated drags
// reach any value, and the field beside it takes exact ones.
struct SliderScale {
  static constexpr int kSteps = 1000;
  static constexpr double kSpan = 10.0;      // a drag: x0.1 ... x10
  static constexpr double kFineSpan = 1.25;  // a Shift drag: x0.8 ... x1.25
  double lo = 0, hi = 1;
  bool log = false;
  bool zeroAtStart = false;  // log scale whose position 0 is the value 0

  static SliderScale forParam(const ParamDesc& d, double current, double span = kSpan);
  int toPos(double v) const;
  double fromPos(int pos) const;
  bool covers(double v) const { return v >= (zeroAtStart ? 0.0 : lo) && v <= hi; }
};

// Spin box that shows numbers compactly (5, 0.045, 0.000092706) instead of a
// fixed number of decimals, with steps that scale with the value; C locale
// whatever the desktop's (util/number_format.h). Any number can be typed: the
// range of the parameter is checked by SliderSpin, which marks the field and
// keeps the text instead of silently putting the old value back.
class NumberSpin : public QDoubleSpinBox {
  Q_OBJECT
 public:
  explicit NumberSpin(QWidget* parent = nullptr);
  QString textFromValue(double v) const override;
  double valueFromText(const QString& text) const override;
  QValidator::State validate(QString& text, int& pos) const override;
};

class SliderSpin : public QWidget {
  Q_OBJECT
 public:
  SliderSpin(const ParamDesc& desc, bool withSlider, QWidget* parent = nullptr);
  double value() const;
  // Sets without emitting edited(). While the field holds a bad value the user
  // typed, showing the unchanged document value keeps the user's text.
  void setValue(double v);
  NumberSpin* spin() const { return spin_; }
  QSlider* slider() const { return slider_; }
  const SliderScale& scale() const { return scale_; }
  // Why the typed value is not used (empty: it is).
  QString error() const;
  // Integers only (parameters of integer kind edited here).
  void setInteger(bool on) { integer_ = on; }

 signals:
  void edited(double v);
  // The reason the typed value is not used; empty once it is fine again.
  void errorChanged(const QString& why);

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  void fromSlider(int pos);
  void fromSpin(double v);
  void placeSlider(double v, double span = SliderScale::kSpan);
  void setError(const QString& why);

  const ParamDesc& desc_;
  NumberSpin* spin_ = nullptr;
  QSlider* slider_ = nullptr;
  SliderScale scale_;
  double shown_ = 0;  // the last value shown or emitted (the document's)
  bool integer_ = false;
};

}  // namespace cl::gui
