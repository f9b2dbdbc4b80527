// The entry point of the ballbar.pdf module (contourlab_ballbar_pdf.so), which
// contourlab-cli loads with dlopen when `ballbar` writes its PDF.
#pragma once

#include <cstddef>

#include "ballbar/circular_test.h"

// Returns 1 when the page was written; else 0 with a message in `error`.
extern "C" int contourlab_write_ballbar_pdf(const cl::analysis::CircularTestResult* r, const char* title,
                                            const char* file, char* error, std::size_t errorSize);

#define CONTOURLAB_BALLBAR_PDF_MODULE "contourlab_ballbar_pdf.so"
#define CONTOURLAB_BALLBAR_PDF_SYMBOL "contourlab_write_ballbar_pdf"
