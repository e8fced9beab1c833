# Python tests (added below)
