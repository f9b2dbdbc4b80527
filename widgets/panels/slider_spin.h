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

// Maps slider positions 0 ... kSteps onto a parameter range. Log scale: position
// 0 is exactly the lower bound when that is 0 (a gain switched off), the other
// positions are spread evenly in log10 from `lo` to `hi`.
struct SliderScale {
  static constexpr int kSteps = 1000;
  double lo = 0, hi = 1;
  bool log = false;
  bool zeroAtStart = false;  // log scale whose range starts at 0

  static SliderScale forParam(const ParamDesc& d, double current);
  int toPos(double v) const;
  double fromPos(int pos) const;
  bool covers(double v) const { return v >= (zeroAtStart ? 0.0 : lo) && v <= hi; }
};

// Spin box that shows numbers compactly (5, 0.045, 1e-06) instead of a fixed
// number of decimals, with steps that scale with the value.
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
  // Sets without emitting edited().
  void setValue(double v);
  NumberSpin* spin() const { return spin_; }
  QSlider* slider() const { return slider_; }

 signals:
  void edited(double v);

 private:
  void fromSlider(int pos);
  void fromSpin(double v);
  void placeSlider(double v);

  const ParamDesc& desc_;
  NumberSpin* spin_ = nullptr;
  QSlider* slider_ = nullptr;
  SliderScale scale_;
};

}  // namespace cl::gui
