# live/: the wire codecs, the radio packet, the sanity checks and the small pieces of the loop.
vsss_add_test(test_live_codec
  SOURCES protocol_codec_test.cpp radio_packet_test.cpp frame_timeline_test.cpp
          referee_score_test.cpp endpoint_test.cpp
  LIBS vsss_live)
# Test suites are named live_<what> so that `ctest -R live` selects exactly this module's tests.
