# Maximum apogee of a sounding rocket with drag and throttleable thrust
# (bang–singular–bang), stated through libopt only.
libopt_add_module(sounding_rocket SOURCES src/sounding_rocket.cc)
