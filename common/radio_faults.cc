#include "common/radio.h"
