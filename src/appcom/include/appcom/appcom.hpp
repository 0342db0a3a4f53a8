// Everything appcom offers, in one include.
#pragma once

#include "appcom/connection.hpp"
#include "appcom/endpoint.hpp"
#include "appcom/errors.hpp"
#include "appcom/event_loop.hpp"
#include "appcom/frame.hpp"
#include "appcom/limits.hpp"
#include "appcom/listener.hpp"
#include "appcom/log.hpp"
#include "appcom/parser.hpp"
#include "appcom/secret.hpp"
#include "appcom/text_file.hpp"
