// Layout rules that keep the docks usable at 1024 x 700 (issue 17.8, docs/gui.md
// "Layout rules"): forms as narrow as their content allows, never cut.
#pragma once

#include <QComboBox>
#include <QLayout>
#include <QTabBar>
#include <QTabWidget>

namespace cl::gui {

// Margins of the layouts inside a dock: nested boxes (dock, tab page, group box)
// each took 9-11 px per side, 60 px of a 300 px dock.
constexpr int kDockMargin = 4;

inline void compactMargins(QLayout* l) { l->setContentsMargins(kDockMargin, kDockMargin, kDockMargin, kDockMargin); }

// The X / Y / Z tabs of the Machine and Control docks. A tab bar with scroll
// buttons asks for a minimum of two buttons plus 75 px (123 px) although its
// three short tabs need only 121: in a narrow dock it got its size hint and sat
// below its own minimum. The axis tabs are few and short, so they never scroll
// nor elide: the bar's minimum is the width of its tabs.
inline void fitAxisTabs(QTabWidget* tabs) {
  tabs->setUsesScrollButtons(false);
  tabs->setElideMode(Qt::ElideNone);
  tabs->tabBar()->setExpanding(false);
}

// A combo box of model names ("Cross-coupled controller (Koren)") asks for
// its longest entry; this one asks for `chars` characters and elides the rest
// of the shown entry (the list that drops down shows them whole; the tooltip
// too).
inline void shrinkableCombo(QComboBox* c, int chars = 14) {
  c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  c->setMinimumContentsLength(chars);
}

}  // namespace cl::gui
