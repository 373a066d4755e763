suspension_add_test(common_tests
  SOURCES test_atomic_file.cpp test_hdf5.cpp test_yaml_reader.cpp test_plot.cpp
  LIBRARIES suspension::common)
