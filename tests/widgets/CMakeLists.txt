# widget tests (issue 7)
