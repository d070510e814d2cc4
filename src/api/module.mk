LIB_SRC += src/api/luz.c src/api/default_scene.c
TEST_SRC += tests/unit/test_api.c
