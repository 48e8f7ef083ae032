// The smooth contact's force laws now live in the public header (plugins
// with their own contact elements use them); kept so kernel sources and
// tests that include "contact_force.h" need no change.
#pragma once

#include "motive/kernel/contact_force.h"
