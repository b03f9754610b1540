// The Cyclone DDS configuration a program uses when none is named: $EYEPLANT_DDS_CONFIG, else the shipped
// loopback configuration (dds/loopback.xml of the data folder, common/data_dir.hpp), else none (Cyclone's defaults).
#pragma once

#include <string>

namespace eyeplant::wire {

std::string default_dds_config();

}  // namespace eyeplant::wire
