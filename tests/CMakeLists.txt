# Unit tests (Catch2) and golden scene tests, all run through ctest.
