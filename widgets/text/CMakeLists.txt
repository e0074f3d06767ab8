# Numbers as the window's panels, cards and texts show them; header-only, for scene, charts and
# panels alike.
add_library(qnav_text INTERFACE ValueText.h ValueRowText.h)
target_link_libraries(qnav_text INTERFACE Qt6::Core)
target_include_directories(qnav_text INTERFACE ${PROJECT_SOURCE_DIR})
