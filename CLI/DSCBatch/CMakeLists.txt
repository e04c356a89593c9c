# DSCBatch: batches of DICOM series and volumes, one DSCSegmentation process per case.
add_executable(DSCBatch DSCBatch.cxx BatchCases.cxx CaseProcess.cxx CaseResult.cxx BatchSummary.cxx SegmentationProcess.cxx)
target_link_libraries(DSCBatch PRIVATE dscsegcli dscio dscsegmentation dscexport dsccliutil)
add_dependencies(DSCBatch DSCSegmentation)  # it runs the cases
dscseg_warnings(DSCBatch)
install(TARGETS DSCBatch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
