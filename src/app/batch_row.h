#pragma once
// Moved to scenario/ (io writes the rows as protobuf too); kept until every include is updated.
#include "scenario/batch_row.h"
