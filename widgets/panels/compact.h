// The X / Y / Z tabs of the Machine and Control docks (issue 17.8).
#pragma once

#include <QTabBar>
#include <QTabWidget>

namespace cl::gui {

// A tab bar with scroll buttons asks for a minimum of two buttons plus 75 px
// (123 px) although its three short tabs need only 121: in a narrow dock it got
// its size hint and sat below its own minimum. The axis tabs are few and short,
// so they never scroll nor elide: the bar's minimum is the width of its tabs,
// and the dock's form (which scrolls) grows by those pixels instead.
inline void fitAxisTabs(QTabWidget* tabs) {
  tabs->setUsesScrollButtons(false);
  tabs->setElideMode(Qt::ElideNone);
  tabs->tabBar()->setExpanding(false);
}

}  // namespace cl::gui
