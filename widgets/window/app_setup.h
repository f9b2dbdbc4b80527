// What the application must do before and right after QApplication exists:
// the OpenGL format of the 3-D view (when built in), names for QSettings, the
// application icon.
#pragma once

class QApplication;

namespace cl::gui {

void prepareApplication();                 // before QApplication
void setupApplication(QApplication& app);  // after it

}  // namespace cl::gui
