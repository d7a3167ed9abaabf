# Serial link protocol tests: CRC-16, XBee frames and API types (shared
# vectors), application messages, round trips and random corruption.
pasillo_add_test(test_link SOURCES
  test_crc16.cpp
  test_xbee_vectors.cpp
  test_frame_parser.cpp
  test_messages.cpp
  test_link_roundtrip.cpp
  test_link_corruption.cpp)

# SHA-256 / HMAC-SHA256 (vectors and OpenSSL as the reference) and signed messages.
find_package(OpenSSL REQUIRED)
pasillo_add_test(test_link_signing SOURCES
  test_sha256_hmac.cpp
  test_message_signing.cpp
  LIBS OpenSSL::Crypto)
