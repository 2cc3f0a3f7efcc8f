# Sources of src/profiles (paths relative to src/).
set(GK_PROFILES_SOURCES
)
