add_library(qnav_robot STATIC
  AmigoBot.h AmigoBot.cpp
  RayCaster.h
  SonarModel.h SonarModel.cpp
)
target_link_libraries(qnav_robot PUBLIC qnav_common PRIVATE qnav_warnings)
