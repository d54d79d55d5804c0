# One subfolder per analysis library; each folder's CMakeLists.txt defines its own target.
file(GLOB _parts LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(p IN LISTS _parts)
  if(IS_DIRECTORY ${p} AND EXISTS ${p}/CMakeLists.txt)
    add_subdirectory(${p})
  endif()
endforeach()
