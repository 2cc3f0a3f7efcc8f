# Sources of src/dynamics (paths relative to src/).
set(GK_DYNAMICS_SOURCES
)
