#include "TraxRules.h"

#include <clang/AST/ASTContext.h>
#include <clang/AST/RecursiveASTVisitor.h>
#include <clang/Basic/Diagnostic.h>
#include <clang/Basic/SourceManager.h>
#include <clang/Lex/Lexer.h>

namespace trax::driver {

namespace {

using namespace clang;

// The custom diagnostics, registered once per compilation.
struct RuleDiagnostics {
  unsigned doubleLiteral, longDoubleLiteral, doubleType, longDoubleType,
      doubleConversion, heapNew, heapDelete, heapCall, missingTraxMain,
      mutableGlobal, byValue;

  explicit RuleDiagnostics(DiagnosticsEngine &d) {
    // Custom diagnostics belong to no warning group: apply -Werror and -w here.
    auto error = DiagnosticsEngine::Error;
    auto warning = d.getIgnoreAllWarnings()  ? DiagnosticsEngine::Ignored
                   : d.getWarningsAsErrors() ? DiagnosticsEngine::Error
                                             : DiagnosticsEngine::Warning;
    doubleLiteral =
        d.getCustomDiagID(error, "double-precision literal: TRaX has only "
                                 "single-precision floats; add the 'f' "
                                 "suffix");
    longDoubleLiteral =
        d.getCustomDiagID(error, "long double literal: TRaX has only "
                                 "single-precision floats; use the 'f' suffix");
    doubleType =
        d.getCustomDiagID(error, "%0 '%1' has type %2: TRaX has no "
                                 "double-precision floats; use 'float'");
    longDoubleType = d.getCustomDiagID(
        error, "%0 '%1' has type %2: TRaX has no long double; use 'float'");
    doubleConversion = d.getCustomDiagID(
        error,
        "%select{implicit|explicit}0 conversion from %1 to %2: TRaX has no "
        "double-precision floats; keep the value a 'float'");
    heapNew =
        d.getCustomDiagID(error, "heap allocation with 'new': TRaX has no "
                                 "heap; use local variables, or global "
                                 "memory (loadi/storei, trax::global<T>)");
    heapDelete = d.getCustomDiagID(error, "'delete': TRaX has no heap");
    heapCall = d.getCustomDiagID(
        error,
        "call to '%0': TRaX has no heap; use local variables, or global memory "
        "(loadi/storei, trax::global<T>)");
    missingTraxMain =
        d.getCustomDiagID(error, "no 'trax_main' function: every TRaX thread "
                                 "starts at 'void trax_main()'");
    mutableGlobal =
        d.getCustomDiagID(warning, "mutable %select{global|static}0 variable "
                                   "'%1': each TRaX thread has its own "
                                   "copy in its local store, so writes are not "
                                   "shared between threads; make it "
                                   "const, or keep shared data in global "
                                   "memory (loadi/storei, trax::global<T>)");
    byValue = d.getCustomDiagID(
        warning, "parameter '%0' passes %1 (%2 bytes) by value: the TRaX "
                 "convention is 'const "
                 "%1 &' (a copy goes through the small local-store stack)");
  }
};

enum class FloatKind { None, Double, LongDouble };

// Looks through pointers, references and arrays for double / long double.
FloatKind doubleIn(QualType type) {
  if (type.isNull() || type->isDependentType())
    return FloatKind::None;
  QualType t = type.getCanonicalType();
  while (true) {
    if (const auto *p = t->getAs<PointerType>())
      t = p->getPointeeType().getCanonicalType();
    else if (const auto *r = t->getAs<ReferenceType>())
      t = r->getPointeeType().getCanonicalType();
    else if (const auto *a = t->getAsArrayTypeUnsafe())
      t = a->getElementType().getCanonicalType();
    else
      break;
  }
  if (t->isSpecificBuiltinType(BuiltinType::Double))
    return FloatKind::Double;
  if (t->isSpecificBuiltinType(BuiltinType::LongDouble))
    return FloatKind::LongDouble;
  return FloatKind::None;
}

bool isPlainDoubleKeyword(TypeLoc loc) {
  if (auto builtin = loc.getAs<BuiltinTypeLoc>())
    return builtin.getTypePtr()->getKind() == BuiltinType::Double;
  return false;
}

class RulesVisitor : public RecursiveASTVisitor<RulesVisitor> {
public:
  RulesVisitor(ASTContext &context, const RuleOptions &options,
               SourceFacts &facts)
      : context_(context), sources_(context.getSourceManager()),
        diags_(context.getDiagnostics()), ids_(diags_), options_(options),
        facts_(facts) {}

  bool VisitFloatingLiteral(FloatingLiteral *literal) {
    SourceLocation loc = literal->getLocation();
    if (!inUserCode(loc))
      return true;
    FloatKind kind = doubleIn(literal->getType());
    if (kind == FloatKind::None)
      return true;
    if (kind == FloatKind::LongDouble) {
      diags_.Report(loc, ids_.longDoubleLiteral);
      return true;
    }
    auto builder = diags_.Report(loc, ids_.doubleLiteral);
    if (!loc.isMacroID()) {
      SourceLocation end =
          Lexer::getLocForEndOfToken(loc, 0, sources_, context_.getLangOpts());
      if (end.isValid())
        builder << FixItHint::CreateInsertion(end, "f");
    }
    return true;
  }

  bool VisitImplicitCastExpr(ImplicitCastExpr *cast) {
    return checkConversion(cast, /*isExplicit=*/false);
  }
  bool VisitExplicitCastExpr(ExplicitCastExpr *cast) {
    return checkConversion(cast, /*isExplicit=*/true);
  }

  bool VisitDeclaratorDecl(DeclaratorDecl *decl) {
    if (decl->isImplicit() || !inUserCode(decl->getLocation()))
      return true;
    if (isa<FunctionDecl>(decl)) {
      auto *function = cast<FunctionDecl>(decl);
      checkFunction(function);
      reportDoubleType(decl, function->getReturnType(), "return type of",
                       function->getFunctionTypeLoc()
                           ? function->getFunctionTypeLoc().getReturnLoc()
                           : TypeLoc());
      return true;
    }
    const char *what = isa<ParmVarDecl>(decl) ? "parameter"
                       : isa<FieldDecl>(decl) ? "field"
                                              : "variable";
    TypeLoc typeLoc = decl->getTypeSourceInfo()
                          ? decl->getTypeSourceInfo()->getTypeLoc()
                          : TypeLoc();
    reportDoubleType(decl, decl->getType(), what, typeLoc);
    if (auto *var = dyn_cast<VarDecl>(decl))
      checkMutableGlobal(var);
    return true;
  }

  bool VisitCXXNewExpr(CXXNewExpr *expr) {
    if (!inUserCode(expr->getBeginLoc()))
      return true;
    const FunctionDecl *op = expr->getOperatorNew();
    if (op && op->isReservedGlobalPlacementOperator())
      return true; // placement new constructs in existing storage
    diags_.Report(expr->getBeginLoc(), ids_.heapNew) << expr->getSourceRange();
    return true;
  }

  bool VisitCXXDeleteExpr(CXXDeleteExpr *expr) {
    if (inUserCode(expr->getBeginLoc()))
      diags_.Report(expr->getBeginLoc(), ids_.heapDelete)
          << expr->getSourceRange();
    return true;
  }

  bool VisitCallExpr(CallExpr *call) {
    if (!inUserCode(call->getBeginLoc()))
      return true;
    const FunctionDecl *callee = call->getDirectCallee();
    if (!callee || !callee->getIdentifier() ||
        !callee->getDeclContext()->getRedeclContext()->isTranslationUnit())
      return true;
    llvm::StringRef name = callee->getName();
    if (name == "malloc" || name == "calloc" || name == "realloc" ||
        name == "free" || name == "aligned_alloc" || name == "posix_memalign")
      diags_.Report(call->getBeginLoc(), ids_.heapCall)
          << name << call->getSourceRange();
    return true;
  }

  void finish() {
    if (!options_.expectTraxMain || facts_.definesTraxMain)
      return;
    if (mainFunction_) {
      // A program written with main(): point at it and offer the rename.
      SourceLocation loc = mainFunction_->getLocation();
      diags_.Report(loc, ids_.missingTraxMain)
          << FixItHint::CreateReplacement(SourceRange(loc, loc), "trax_main");
    } else {
      diags_.Report(ids_.missingTraxMain);
    }
  }

private:
  bool inUserCode(SourceLocation loc) const {
    if (loc.isInvalid())
      return false;
    return !sources_.isInSystemHeader(sources_.getExpansionLoc(loc));
  }

  bool checkConversion(CastExpr *cast, bool isExplicit) {
    if (!inUserCode(cast->getExprLoc()))
      return true;
    // `(double)i` is a no-op explicit cast around an implicit conversion:
    // report it once, as the explicit conversion it is.
    if (!isExplicit &&
        llvm::cast<ImplicitCastExpr>(cast)->isPartOfExplicitCast())
      return true;
    QualType to = cast->getType();
    QualType from = isExplicit ? cast->getSubExpr()->IgnoreImpCasts()->getType()
                               : cast->getSubExpr()->getType();
    bool toDouble = to->isRealFloatingType() && doubleIn(to) != FloatKind::None;
    if (!toDouble || doubleIn(from) != FloatKind::None ||
        !from->isArithmeticType())
      return true;
    diags_.Report(cast->getExprLoc(), ids_.doubleConversion)
        << (isExplicit ? 1 : 0) << from << to
        << cast->getSubExpr()->getSourceRange();
    return true;
  }

  void reportDoubleType(NamedDecl *decl, QualType type, const char *what,
                        TypeLoc typeLoc) {
    FloatKind kind = doubleIn(type);
    if (kind == FloatKind::None)
      return;
    SourceLocation loc = typeLoc ? typeLoc.getBeginLoc() : decl->getLocation();
    if (loc.isInvalid())
      loc = decl->getLocation();
    std::string name = decl->getDeclName().isIdentifier()
                           ? decl->getName().str()
                           : decl->getNameAsString();
    auto builder = diags_.Report(
        loc, kind == FloatKind::Double ? ids_.doubleType : ids_.longDoubleType);
    builder << what << name << type;
    if (typeLoc && isPlainDoubleKeyword(typeLoc) && !loc.isMacroID())
      builder << FixItHint::CreateReplacement(typeLoc.getSourceRange(),
                                              "float");
  }

  void checkFunction(FunctionDecl *function) {
    if (function->isThisDeclarationADefinition() && function->getIdentifier() &&
        function->getDeclContext()->getRedeclContext()->isTranslationUnit()) {
      if (function->getName() == "trax_main")
        facts_.definesTraxMain = true;
      // Freestanding C++ has no special main (isMain() is false): match the
      // name.
      if (function->getName() == "main")
        mainFunction_ = function;
    }
    if (!options_.warnByValue || function->isDeleted() ||
        function->isDefaulted())
      return;
    if (isa<CXXConstructorDecl>(function) || !function->isFirstDecl())
      return;
    for (ParmVarDecl *param : function->parameters()) {
      QualType type = param->getType();
      if (type->isDependentType() || !type->isRecordType() ||
          type->isIncompleteType())
        continue;
      uint64_t bytes = context_.getTypeSizeInChars(type).getQuantity();
      if (bytes <= options_.byValueLimitBytes)
        continue;
      std::string typeName =
          type.getUnqualifiedType().getAsString(context_.getPrintingPolicy());
      auto builder =
          diags_.Report(param->getLocation().isValid() ? param->getLocation()
                                                       : param->getBeginLoc(),
                        ids_.byValue);
      builder << param->getName() << typeName << static_cast<unsigned>(bytes);
      if (TypeSourceInfo *info = param->getTypeSourceInfo()) {
        SourceRange range = info->getTypeLoc().getSourceRange();
        if (range.isValid() && !range.getBegin().isMacroID()) {
          std::string written =
              Lexer::getSourceText(CharSourceRange::getTokenRange(range),
                                   sources_, context_.getLangOpts())
                  .str();
          if (!written.empty())
            builder << FixItHint::CreateReplacement(range,
                                                    "const " + written + " &");
        }
      }
    }
  }

  void checkMutableGlobal(VarDecl *var) {
    if (!options_.warnMutableGlobals || !var->hasGlobalStorage() ||
        !var->isFirstDecl())
      return;
    if (var->getType().isConstQualified() || var->isConstexpr() ||
        var->getType()->isReferenceType())
      return;
    if (var->getType()->isDependentType() || isa<ParmVarDecl>(var))
      return;
    diags_.Report(var->getLocation(), ids_.mutableGlobal)
        << (var->isStaticLocal() ? 1 : 0) << var->getName();
  }

  ASTContext &context_;
  SourceManager &sources_;
  DiagnosticsEngine &diags_;
  RuleDiagnostics ids_;
  const RuleOptions &options_;
  SourceFacts &facts_;
  FunctionDecl *mainFunction_ = nullptr;
};

class RulesConsumer : public ASTConsumer {
public:
  RulesConsumer(const RuleOptions &options, SourceFacts &facts)
      : options_(options), facts_(facts) {}
  void HandleTranslationUnit(ASTContext &context) override {
    RulesVisitor visitor(context, options_, facts_);
    visitor.TraverseDecl(context.getTranslationUnitDecl());
    visitor.finish();
  }

private:
  RuleOptions options_;
  SourceFacts &facts_;
};

} // namespace

std::unique_ptr<clang::ASTConsumer>
createTraxRulesConsumer(clang::CompilerInstance &, const RuleOptions &options,
                        SourceFacts &facts) {
  return std::make_unique<RulesConsumer>(options, facts);
}

} // namespace trax::driver
