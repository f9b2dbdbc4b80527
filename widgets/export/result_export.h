// Writing results to files: the trace as CSV (the CLI's trace.csv), the metrics
// as JSON (metrics.json), CSV or Markdown. Files are written atomically (a
// temporary file renamed over the target), so a failed export leaves nothing
// half-written behind.
#pragma once

#include <QString>

#include <string>

#include "runner/run_types.h"

namespace cl::gui {

std::string metricsCsv(const RunOutput& out);
std::string metricsMarkdown(const RunOutput& out);
std::string metricsJsonText(const RunOutput& out);
std::string traceCsv(const RunOutput& out);

bool writeTextFile(const QString& file, const std::string& text, QString* error = nullptr);

enum class MetricsFormat { Json, Csv, Markdown };
// From the file's extension (.json, .csv, .md / .markdown); Json when unknown.
MetricsFormat metricsFormatFor(const QString& file);
bool exportMetrics(const RunOutput& out, const QString& file, QString* error = nullptr);
bool exportTrace(const RunOutput& out, const QString& file, QString* error = nullptr);

}  // namespace cl::gui
