# fuzz/: libFuzzer targets (-DHEXGAP_FUZZ=ON with clang). The targets and
# their replay driver arrive with the fuzzing issue; nothing is built yet.
if(HEXGAP_FUZZ)
  message(WARNING "HEXGAP_FUZZ=ON: no fuzz targets exist yet")
endif()
