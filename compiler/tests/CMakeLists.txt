# unit tests: see below
