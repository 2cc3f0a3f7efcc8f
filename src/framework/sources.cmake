# Sources of src/framework (paths relative to src/).
set(GK_FRAMEWORK_SOURCES
)
