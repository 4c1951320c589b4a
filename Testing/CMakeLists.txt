# Test suites: Core/ (GoogleTest, no GL), VTK/ (VTK classes, no GL), Rendering/ (under a display).
add_subdirectory(Core)
add_subdirectory(VTK)
add_subdirectory(Install)
