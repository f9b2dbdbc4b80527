# CLI golden-file tests
