ropewrap_stage(report
  SOURCES image_page.cpp
  PUBLIC_LINKS ropewrap::core)
