TEST_SRC += tests/unit/test_api.c tests/unit/test_regress.c tests/unit/test_layers.c
