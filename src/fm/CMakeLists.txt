# grab_tamp_fm: the FM-spec clients (offline spec library, OpenAI-compatible
# HTTP backend over libcurl) and predicate-name normalization. No ROS headers.
find_package(CURL REQUIRED)

add_library(grab_tamp_fm
  src/fm_settings.cpp
  src/http_client.cpp
  src/offline_backend.cpp
  src/openai_backend.cpp
  src/predicate_normalizer.cpp
  src/region_ranking.cpp
)
target_include_directories(grab_tamp_fm PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(grab_tamp_fm PUBLIC grab_tamp_core PRIVATE CURL::libcurl)
set_target_properties(grab_tamp_fm PROPERTIES POSITION_INDEPENDENT_CODE ON)
