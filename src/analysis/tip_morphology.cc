// Placeholder: the morphology of analysis/tip.h is being written.
#include "analysis/tip.h"
