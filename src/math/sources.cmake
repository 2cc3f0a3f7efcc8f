# Sources of src/math (paths relative to src/).
set(GK_MATH_SOURCES
  math/attitude.cpp
  math/bang_bang.cpp
  math/cubic_spline.cpp
)
