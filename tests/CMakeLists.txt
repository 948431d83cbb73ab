# Cross-stage tests (golden files, bad inputs, CLI). Unit tests sit beside their stage.
