// The sections of docs/user-guide.md the program opens by name: the anchor of a
// heading is its GitHub-style slug (help_browser.h, slugOf), so "### The Path dock"
// is "the-path-dock". A test checks that every section here is a heading of the guide.
#pragma once

#include <QString>
#include <QStringList>

namespace cl::help {

// The section of a dock by the dock's name (path, machine, control, results,
// cutting, tuning); empty for an unknown dock.
QString dockSection(const QString& dockName);
// Every section the program refers to.
QStringList knownSections();

}  // namespace cl::help
