# GUI/Xvfb tests (issues 7, 8)
