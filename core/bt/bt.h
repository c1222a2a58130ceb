// The behaviour-tree engine (core/bt): statuses, nodes, composites and decorators of the source
// design, tree files in the BehaviorTree.CPP v4 XML format, the factory, tracing and printing.
#pragma once
#include "core/bt/composites.h"
#include "core/bt/decorators.h"
#include "core/bt/factory.h"
#include "core/bt/node.h"
#include "core/bt/params.h"
#include "core/bt/status.h"
#include "core/bt/tick_recorder.h"
#include "core/bt/tree.h"
#include "core/bt/tree_definition.h"
#include "core/bt/tree_loader.h"
#include "core/bt/tree_printer.h"
#include "core/bt/vocabulary.h"
