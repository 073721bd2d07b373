"""The command line and the tools around the models: CSV, follow, bench, report, accuracy."""
