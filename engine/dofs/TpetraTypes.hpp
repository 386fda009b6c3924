// The Tpetra types gyrify uses, by forward declaration only (Debian's Trilinos instantiates
// Scalar = double, LocalOrdinal = int, GlobalOrdinal = long long on the Serial node: the defaults).
// Include the full Tpetra headers only in .cpp files that touch the objects.
#pragma once

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>
#include <Tpetra_CrsGraph_fwd.hpp>
#include <Tpetra_CrsMatrix_fwd.hpp>
#include <Tpetra_Import_fwd.hpp>
#include <Tpetra_Map_fwd.hpp>
#include <Tpetra_MultiVector_fwd.hpp>
#include <Tpetra_Vector_fwd.hpp>

namespace gyrify {

using LO = int;
using GO = long long;
using Map = Tpetra::Map<>;
using Vector = Tpetra::Vector<>;
using MultiVector = Tpetra::MultiVector<>;
using CrsGraph = Tpetra::CrsGraph<>;
using CrsMatrix = Tpetra::CrsMatrix<>;
using Import = Tpetra::Import<>;
using Comm = Teuchos::Comm<int>;
using Teuchos::RCP;

}  // namespace gyrify
