# The core libraries, one per module (include/aerial_lift/<module>/ holds the public headers).
add_subdirectory(core)
add_subdirectory(pointcloud)
add_subdirectory(scene)
add_subdirectory(geometry)
add_subdirectory(field)
add_subdirectory(cluster)
add_subdirectory(eval)
