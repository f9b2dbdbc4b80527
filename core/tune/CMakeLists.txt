# The optimiser on the contour error of a tuning set (NLopt). docs/tuning.md.
