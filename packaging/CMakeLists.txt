# packaging: CPack, desktop files
