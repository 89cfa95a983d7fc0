# The match log: an MCAP writer and reader written from the specification (zstd chunks, indexes,
# summary), and the recorder, a DDS subscriber that writes every topic of a match into one.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(ZLIB REQUIRED)

fourlegs_add_module(fourlegs_mcap
  SOURCES src/records.cpp src/mcap_writer.cpp src/mcap_reader.cpp
  PRIVATE PkgConfig::ZSTD ZLIB::ZLIB)

fourlegs_add_module(fourlegs_recorder
  SOURCES src/recorder.cpp
  PUBLIC fourlegs_mcap fourlegs_comms
  PRIVATE fourlegs_league)
