/* The codec round trip with double physical values (rig library); the
 * program is in can_codec_roundtrip.h. */
#include "can_codec_roundtrip.h"
