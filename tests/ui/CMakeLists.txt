# UI tests: Qt Test drives the real Studio window; they need an X display (Xvfb in CI).
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
set(CMAKE_AUTOMOC ON)

add_executable(glint_ui_tests test_studio.cpp studio_fixture.cpp)
target_include_directories(glint_ui_tests PRIVATE .)
target_link_libraries(glint_ui_tests PRIVATE glint::ui glint_test_support Qt6::Test)
target_compile_definitions(glint_ui_tests PRIVATE GLINT_STUDIO="$<TARGET_FILE:glint-studio>"
  GLINT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
add_dependencies(glint_ui_tests glint-studio)
glint_target_defaults(glint_ui_tests)
vtk_module_autoinit(TARGETS glint_ui_tests MODULES ${VTK_LIBRARIES})

# One CTest entry per test function.
set(glint_ui_test_functions
  opensDemoWithOneLayerPlaced
  keyedShotKeepsItsKeysThroughAnEditAndASave
  timelineKeysAnOffsetAndScrubsBetweenTheKeys
  keyedFieldShowsItsStateAndInsertKeyKeysIt
  autosaveRestoresAfterAKilledProcess
  pinnedHighlightStaysOnTheSurfaceAndItsKeysMoveIt
  escapeCancelsADragAndRestoresItsStart
  cameraKeysMoveTheViewWithTheFrame
  changesSinceTheKeyAreDrawnAndPinsKeyWhatIsShown
  dragMovesHighlightOverSurfaceAndUndoRestores
  rotateWithRingAndModifierDrag
  scaleWithHandlesAndWheel
  numericFieldsEditTheSameValues
  brokenFilesShowTheReasonAndKeepTheDocument
  paintingInThePainterChangesTheTextureWithItsOwnUndo
  oneBrushSizeInThePainterAndOnTheModel
  paintingOnTheModelLandsInTheTextureThroughTheProjector
  layersOnDifferentPartsWithRegions
  aCharactersPartsAreRegionsByName
  aCharactersClipPlaysAndTheHighlightRidesOnItsPart
  aFrameNotPosedYetLeavesTheLastCompleteFrameOnShow
  saveQuitReopenFindsEverything
  lightGizmoDragMovesTheLight
  viewportSurvivesReparentingAndResizing
  droppingAFileOpensIt
  cancellingALoadKeepsTheDocument
  commandLineHelpErrorsAndScreenshot
  compareViewMeasuresCoverage
  compareHalfwayPaneHonoursTheRegion
  comparingACharacterMeasuresTheFrameOnShow
  zoomAndReopenKeepTheModelInView
  savedFilesStayBelowTheDocument
  saveAfterTheTexturesFolderVanishedWritesEveryTexture
  aFailedSaveKeepsTheDocumentAndThePreviousSet
  sameDocumentLightAndCameraGiveTheSamePicture
  comparePanesFrameTheModel
  gizmoAndTextureShowTheSameProjector
  outlineWidthFollowsTheSettingThroughFrameAll
  openingADocumentKeepsTheWindowSize
  texturesPanelFollowsTheCurrentLayer
  openDialogListsEveryFormatAndProgressFits
  documentProblemsAreNamedOnOpen
  layerWithNoLitPointSaysSo
  recentFilesAreCanonicalAbsolutePaths
  relativeOpenSavesLikeAbsolute)
# Under the sanitizers, memory errors and undefined behaviour stop a test, but leaks are not
# counted here: Qt, D-Bus, fontconfig and Mesa keep process-lifetime allocations that LeakSanitizer
# cannot tell from ours (the core's unit tests check leaks).
set(glint_ui_environment "QT_QPA_PLATFORM=xcb")
if(GLINT_SANITIZERS)
  list(APPEND glint_ui_environment "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1")
endif()
foreach(fn IN LISTS glint_ui_test_functions)
  add_test(NAME Studio.${fn} COMMAND glint_ui_tests ${fn})
  set_tests_properties(Studio.${fn} PROPERTIES LABELS ui TIMEOUT 600
    ENVIRONMENT "${glint_ui_environment}")
endforeach()
