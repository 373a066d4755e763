# io: the file layer of suspension::common (../core/CMakeLists.txt defines the target; the
# two folders are one installed library): atomic writes with every write checked (the
# fault policy is in README.md), a small RAII HDF5 layer with units and provenance
# attributes, validated YAML reading (unknown keys are errors), gnuplot PNGs started
# without a shell. On core only. yaml-cpp and HDF5 are public: io's headers include
# yaml-cpp's, and in-tree users of <hdf5.h> get its include path from here.
target_sources(suspension_common PRIVATE
  atomic_file.cpp
  hdf5.cpp
  yaml_reader.cpp
  plot.cpp)
target_link_libraries(suspension_common PUBLIC yaml-cpp hdf5::hdf5)
if(SUSPENSION_INSTALL)
  suspension_install_common_headers(io atomic_file hdf5 plot yaml_reader)
endif()
