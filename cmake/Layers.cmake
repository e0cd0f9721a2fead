# The layers of engine/: for each folder, the folders its code may include (and links to). Passes (render,
# voxel, gi) are siblings: none includes another; only frame/ connects them. shaders/shared/interop.h is
# below everything. Read by CMakeLists.txt (targets) and cmake/CheckLayers.cmake (the `layers` test).
set(SVOGI_LAYERS settings scene octree cpu gl platform ui resources render voxel gi frame app)
set(SVOGI_LAYER_settings "")
set(SVOGI_LAYER_scene "")
set(SVOGI_LAYER_octree scene)
set(SVOGI_LAYER_cpu scene octree)
set(SVOGI_LAYER_gl cpu)
set(SVOGI_LAYER_platform gl)
set(SVOGI_LAYER_ui settings platform gl)
set(SVOGI_LAYER_resources gl platform scene octree)
set(SVOGI_LAYER_render settings resources ui gl platform scene octree)
set(SVOGI_LAYER_voxel settings resources ui gl platform scene octree)
set(SVOGI_LAYER_gi settings resources ui gl platform scene octree)
set(SVOGI_LAYER_frame settings render voxel gi resources ui gl platform scene octree cpu)
set(SVOGI_LAYER_app settings frame render voxel gi resources ui gl platform scene octree cpu)
