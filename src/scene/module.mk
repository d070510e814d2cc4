LIB_SRC += src/scene/scene.c src/scene/commit.c src/scene/accel.c
