// The export module (docs/export.md): `vsss export LOG --mcap OUT.mcap`. The CLI includes this
// header; the writer and the messages are public for the tests and for other exporters.
#pragma once
#include "export/json_schemas.h"
#include "export/match_messages.h"
#include "export/mcap_export.h"
#include "export/mcap_writer.h"
#include "export/scene_messages.h"
