# widgets (issue 7) land here
