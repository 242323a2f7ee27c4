# The tree's shape (README, "Layout"): every path a doc or a comment cites
# exists, programs are a page and files one idea, and no program links a
# library it does not use.
set(LT_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME Layout.EveryCitedPathExists COMMAND bash ${LT_DIR}/cited_paths.sh ${PROJECT_SOURCE_DIR})
add_test(NAME Layout.MainsAreAPageAndFilesOneIdea COMMAND bash ${LT_DIR}/file_lengths.sh ${PROJECT_SOURCE_DIR})
add_test(NAME Layout.ProgramsLinkOnlyTheLibrariesTheyUse COMMAND bash ${LT_DIR}/program_links.sh ${PROJECT_BINARY_DIR})
set_tests_properties(Layout.EveryCitedPathExists Layout.MainsAreAPageAndFilesOneIdea
                     Layout.ProgramsLinkOnlyTheLibrariesTheyUse PROPERTIES TIMEOUT 120)
