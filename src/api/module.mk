LIB_SRC += src/api/luz.c src/api/default_scene.c src/api/preview_api.c src/api/mesh_api.c
