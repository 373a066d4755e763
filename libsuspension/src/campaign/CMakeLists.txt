# suspension_campaign (suspension::campaign): the ensembles over concentration that make the
# mu_s(c) table (Fig. 3 of the seed paper), its closure fits, Fig. 3, the error against
# CPU-hours, resumable campaigns over a worker pool and optionally MPI ranks, and the
# `suspension campaign` command. Runs go through the channel driver (suspension::run);
# the methods (PD, SPH when built) register explicitly here.
suspension_engine_library(campaign PIC
  SOURCES scene.cpp scene_parameters.cpp mu0_from.cpp lock.cpp record.cpp table.cpp budget.cpp products.cpp figure3.cpp error_vs_cost.cpp pool.cpp mpi_transport.cpp campaign.cpp worker_rank.cpp extremes.cpp demo.cpp
  PUBLIC suspension::run
         suspension::analysis
         suspension::closure
  PRIVATE $<BUILD_INTERFACE:suspension::common>
          $<BUILD_INTERFACE:hdf5::hdf5>
          $<BUILD_INTERFACE:yaml-cpp>
          $<BUILD_INTERFACE:Threads::Threads>)

# The methods a campaign can run: PD always (when built), SPH once it registers.
if(TARGET suspension_pd)
  target_link_libraries(suspension_campaign PRIVATE suspension_pd)
  target_compile_definitions(suspension_campaign PRIVATE SUSPENSION_CAMPAIGN_HAVE_PD)
endif()
if(TARGET suspension_sph AND EXISTS ${SUSPENSION_INCLUDE_DIR}/suspension/methods/sph/register.hpp)
  target_link_libraries(suspension_campaign PRIVATE suspension_sph)
  target_compile_definitions(suspension_campaign PRIVATE SUSPENSION_CAMPAIGN_HAVE_SPH)
endif()

# MPI is optional: without it a campaign runs in one process (and refuses a multi-rank launch).
find_package(MPI QUIET COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(suspension_campaign PRIVATE $<BUILD_INTERFACE:MPI::MPI_CXX>)
  target_compile_definitions(suspension_campaign PRIVATE SUSPENSION_CAMPAIGN_HAVE_MPI)
  set(SUSPENSION_CAMPAIGN_HAVE_MPI ON CACHE INTERNAL "campaign built with MPI")
  message(STATUS "suspension campaign: MPI found (MPI ${MPI_CXX_VERSION}): mpirun spreads campaigns")
else()
  set(SUSPENSION_CAMPAIGN_HAVE_MPI OFF CACHE INTERNAL "campaign built with MPI")
  message(STATUS "suspension campaign: no MPI found: campaigns run in one process")
endif()

# `suspension campaign ...`
set_property(GLOBAL APPEND PROPERTY SUSPENSION_APP_SOURCES
  ${PROJECT_SOURCE_DIR}/libsuspension/src/app/campaign_command.cpp)
set_property(GLOBAL APPEND PROPERTY SUSPENSION_APP_LIBRARIES suspension_campaign)

