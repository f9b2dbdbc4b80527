# the GUI (issue 7) lands here
