#include "TraxRules.h"

#include <clang/AST/ASTContext.h>
#include <clang/AST/RecursiveASTVisitor.h>
#include <clang/Basic/Diagnostic.h>
#include <clang/Basic/DiagnosticSema.h>
#include <clang/Basic/SourceManager.h>
#include <clang/Lex/Lexer.h>
#include <llvm/ADT/DenseMap.h>

#include <optional>

namespace trax::driver {

namespace {

using namespace clang;

// The custom diagnostics, registered once per compilation.
struct RuleDiagnostics {
  unsigned doubleLiteral, longDoubleLiteral, doubleType, doubleAlias,
      doubleTemplateArgument, doubleBase, doubleCall, doubleValue,
      doubleConversion, variadicPromotion, heapNew, heapDelete, heapCall,
      threadLocal, missingTraxMain, mutableGlobal, byValue;

  explicit RuleDiagnostics(DiagnosticsEngine &d) {
    // Custom diagnostics belong to no warning group: apply -Werror and -w here.
    auto error = DiagnosticsEngine::Error;
    auto warning = d.getIgnoreAllWarnings()  ? DiagnosticsEngine::Ignored
                   : d.getWarningsAsErrors() ? DiagnosticsEngine::Error
                                             : DiagnosticsEngine::Warning;
    // %N selects the reason's wording: 0 double, 1 long double.
    // clang-format off
#define TRAX_NO_DOUBLE(N) \
  "TRaX has no %select{double-precision floats|long double}" #N "; use 'float'"
    // clang-format on
    doubleLiteral =
        d.getCustomDiagID(error, "double-precision literal: TRaX has only "
                                 "single-precision floats; add the 'f' "
                                 "suffix");
    longDoubleLiteral =
        d.getCustomDiagID(error, "long double literal: TRaX has only "
                                 "single-precision floats; use the 'f' suffix");
    doubleType =
        d.getCustomDiagID(error, "%0 '%1' has type %2: " TRAX_NO_DOUBLE(3));
    doubleAlias = d.getCustomDiagID(
        error, "type alias '%0' names %1: " TRAX_NO_DOUBLE(2));
    doubleTemplateArgument =
        d.getCustomDiagID(error, "template argument %0: " TRAX_NO_DOUBLE(1));
    doubleBase = d.getCustomDiagID(error, "base class %0: " TRAX_NO_DOUBLE(1));
    // %2: 0 no float version known, 1 the float version %3, 2 the same with
    // the integer argument that chose the double version.
    doubleCall = d.getCustomDiagID(
        error, "call to '%0' returns %1: TRaX has no %select{double-precision "
               "floats|long double}4; %select{call a function on "
               "'float'|call '%3'|an integer argument selects the double "
               "version: call '%3', or pass float arguments}2");
    doubleValue = d.getCustomDiagID(
        error, "%select{this temporary|'%1'}0 has type %2: " TRAX_NO_DOUBLE(3));
#undef TRAX_NO_DOUBLE
    doubleConversion = d.getCustomDiagID(
        error,
        "%select{implicit|explicit}0 conversion from %1 to %2: TRaX has no "
        "double-precision floats; keep the value a 'float'");
    variadicPromotion = d.getCustomDiagID(
        error, "float argument to variadic function '%0' is promoted to "
               "'double' (C's default argument promotion): TRaX has no "
               "double-precision floats; pass it to a parameter of type "
               "'float' (in C++, trax.hpp's printf takes floats)");
    heapNew =
        d.getCustomDiagID(error, "heap allocation with 'new': TRaX has no "
                                 "heap; use local variables, or global "
                                 "memory (loadi/storei, trax::global<T>)");
    heapDelete = d.getCustomDiagID(error, "'delete': TRaX has no heap");
    heapCall = d.getCustomDiagID(
        error,
        "call to '%0': TRaX has no heap; use local variables, or global memory "
        "(loadi/storei, trax::global<T>)");
    threadLocal = d.getCustomDiagID(
        error, "thread-local variable '%0': TRaX has no thread-local storage; "
               "every TRaX thread already has its own copy of each global, so "
               "drop '%1'");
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

enum class FloatKind : uint8_t { None, Double, LongDouble };

FloatKind either(FloatKind a, FloatKind b) {
  return a != FloatKind::None ? a : b;
}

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

// What a type, as written or as an expression has it, brings to the user's
// code: nothing; a double that a declaration of the user's answers for (an
// alias, a record's field, a template argument written elsewhere); or a double
// to report where the type appears.
enum class Finding : uint8_t { None, Covered, Double, LongDouble };

bool reportable(Finding f) {
  return f == Finding::Double || f == Finding::LongDouble;
}
unsigned reasonIndex(Finding f) { return f == Finding::LongDouble ? 1 : 0; }
Finding finding(FloatKind k) {
  return k == FloatKind::Double       ? Finding::Double
         : k == FloatKind::LongDouble ? Finding::LongDouble
                                      : Finding::None;
}
Finding combine(Finding a, Finding b) {
  if (reportable(a))
    return a;
  if (reportable(b))
    return b;
  return a == Finding::Covered || b == Finding::Covered ? Finding::Covered
                                                        : Finding::None;
}

// Finds double and long double inside types, with a cache per type (the
// front end asks about the type of every declaration and many expressions).
// A type "holds" a double through pointers, references, arrays, function
// types, the fields and bases of records and the type arguments of
// class-template specialisations (glm::vec<3, double>).
class DoubleTypes {
public:
  DoubleTypes(ASTContext &context)
      : context_(context), sources_(context.getSourceManager()) {}

  bool isUserDecl(const Decl *decl) const {
    SourceLocation loc = decl->getLocation();
    return loc.isValid() &&
           !sources_.isInSystemHeader(sources_.getExpansionLoc(loc));
  }

  // Any double in the type, the user's own records included: an operand
  // that holds one explains a double result.
  bool holdsAny(QualType type) {
    return !type.isNull() && held(type.getCanonicalType().getTypePtr(),
                                  /*userRecords=*/true) != FloatKind::None;
  }

  // What `type` brings where it is used. `declared`: the type of a
  // declaration, where `auto` and `decltype` bring nothing of their own (the
  // initializer or the expression is checked).
  Finding find(QualType type, bool declared) {
    if (type.isNull())
      return Finding::None;
    auto &cache = declared ? foundDeclared_ : foundUsed_;
    auto known = cache.find(type.getAsOpaquePtr());
    if (known != cache.end())
      return known->second;
    Finding result = walk(type, declared);
    cache[type.getAsOpaquePtr()] = result;
    return result;
  }

private:
  Finding fromCanonical(QualType type) {
    return finding(
        held(type.getCanonicalType().getTypePtr(), /*userRecords=*/false));
  }

  Finding walkTemplateArguments(ArrayRef<TemplateArgument> args,
                                bool declared) {
    Finding result = Finding::None;
    for (const TemplateArgument &arg : args) {
      if (arg.getKind() == TemplateArgument::Type)
        result = combine(result, find(arg.getAsType(), declared));
      else if (arg.getKind() == TemplateArgument::Pack)
        result = combine(result,
                         walkTemplateArguments(arg.pack_elements(), declared));
      if (reportable(result))
        break;
    }
    return result;
  }

  Finding walk(QualType type, bool declared) {
    const Type *t = type.getTypePtr();
    switch (t->getTypeClass()) {
    case Type::Typedef: {
      // The user's alias is reported where it is declared, once.
      if (isUserDecl(cast<TypedefType>(t)->getDecl()))
        return Finding::Covered;
      return fromCanonical(type);
    }
    case Type::Using:
      return find(cast<UsingType>(t)->getUnderlyingType(), declared);
    case Type::Elaborated:
      return find(cast<ElaboratedType>(t)->getNamedType(), declared);
    case Type::Decayed:
    case Type::Adjusted:
      return find(cast<AdjustedType>(t)->getOriginalType(), declared);
    case Type::SubstTemplateTypeParm:
      return find(cast<SubstTemplateTypeParmType>(t)->getReplacementType(),
                  declared);
    case Type::Auto:
    case Type::DeducedTemplateSpecialization: {
      QualType deduced = cast<DeducedType>(t)->getDeducedType();
      return declared || deduced.isNull() ? Finding::None
                                          : find(deduced, declared);
    }
    case Type::Decltype:
    case Type::TypeOfExpr:
    case Type::TypeOf:
    case Type::UnaryTransform:
      return declared ? Finding::None : fromCanonical(type);
    case Type::Pointer:
      return find(cast<PointerType>(t)->getPointeeType(), declared);
    case Type::LValueReference:
    case Type::RValueReference:
      return find(cast<ReferenceType>(t)->getPointeeTypeAsWritten(), declared);
    case Type::MemberPointer:
      return find(cast<MemberPointerType>(t)->getPointeeType(), declared);
    case Type::ConstantArray:
    case Type::IncompleteArray:
    case Type::VariableArray:
    case Type::DependentSizedArray:
      return find(cast<ArrayType>(t)->getElementType(), declared);
    case Type::FunctionProto: {
      const auto *proto = cast<FunctionProtoType>(t);
      Finding result = find(proto->getReturnType(), declared);
      for (QualType param : proto->getParamTypes())
        result = combine(result, find(param, declared));
      return result;
    }
    case Type::TemplateSpecialization: {
      const auto *special = cast<TemplateSpecializationType>(t);
      // The user's template: its written arguments are checked where they
      // are written.
      if (TemplateDecl *pattern =
              special->getTemplateName().getAsTemplateDecl())
        if (isUserDecl(pattern))
          return Finding::Covered;
      Finding result =
          walkTemplateArguments(special->template_arguments(), declared);
      if (result != Finding::None)
        return result;
      return fromCanonical(type);
    }
    case Type::Record:
      if (isUserDecl(cast<RecordType>(t)->getDecl()))
        return Finding::None; // its fields are checked where they are
      return fromCanonical(type);
    case Type::InjectedClassName:
    case Type::TemplateTypeParm:
    case Type::DependentName:
    case Type::DependentTemplateSpecialization:
      return Finding::None;
    default:
      // Other sugar (parentheses, attributes, macro-qualified) is looked
      // through; the rest is judged on its canonical type.
      if (QualType next = type.getSingleStepDesugaredType(context_);
          next != type)
        return find(next, declared);
      return fromCanonical(type);
    }
  }

  FloatKind held(const Type *canonical, bool userRecords) {
    if (canonical->isDependentType())
      return FloatKind::None;
    auto &cache = userRecords ? heldAll_ : heldForeign_;
    auto [slot, inserted] = cache.try_emplace(canonical, FloatKind::None);
    if (!inserted)
      return slot->second; // known, or being computed (a cycle through a
                           // pointer to the record itself)
    FloatKind result = compute(canonical, userRecords);
    cache[canonical] = result;
    return result;
  }

  FloatKind heldArguments(ArrayRef<TemplateArgument> args, bool userRecords) {
    FloatKind result = FloatKind::None;
    for (const TemplateArgument &arg : args) {
      if (arg.getKind() == TemplateArgument::Type)
        result =
            either(result, held(arg.getAsType().getCanonicalType().getTypePtr(),
                                userRecords));
      else if (arg.getKind() == TemplateArgument::Pack)
        result =
            either(result, heldArguments(arg.pack_elements(), userRecords));
    }
    return result;
  }

  FloatKind compute(const Type *t, bool userRecords) {
    auto inner = [&](QualType q) {
      return held(q.getCanonicalType().getTypePtr(), userRecords);
    };
    if (const auto *builtin = dyn_cast<BuiltinType>(t)) {
      if (builtin->getKind() == BuiltinType::Double)
        return FloatKind::Double;
      if (builtin->getKind() == BuiltinType::LongDouble)
        return FloatKind::LongDouble;
      return FloatKind::None;
    }
    if (const auto *p = dyn_cast<PointerType>(t))
      return inner(p->getPointeeType());
    if (const auto *r = dyn_cast<ReferenceType>(t))
      return inner(r->getPointeeType());
    if (const auto *m = dyn_cast<MemberPointerType>(t))
      return inner(m->getPointeeType());
    if (const auto *a = dyn_cast<ArrayType>(t))
      return inner(a->getElementType());
    if (const auto *c = dyn_cast<ComplexType>(t))
      return inner(c->getElementType());
    if (const auto *v = dyn_cast<VectorType>(t))
      return inner(v->getElementType());
    if (const auto *a = dyn_cast<AtomicType>(t))
      return inner(a->getValueType());
    if (const auto *f = dyn_cast<FunctionType>(t)) {
      FloatKind result = inner(f->getReturnType());
      if (const auto *proto = dyn_cast<FunctionProtoType>(f))
        for (QualType param : proto->getParamTypes())
          result = either(result, inner(param));
      return result;
    }
    const auto *recordType = dyn_cast<RecordType>(t);
    if (!recordType)
      return FloatKind::None;
    const RecordDecl *record = recordType->getDecl();
    if (!userRecords && isUserDecl(record))
      return FloatKind::None; // its fields are checked where they are
    FloatKind result = FloatKind::None;
    if (const auto *special = dyn_cast<ClassTemplateSpecializationDecl>(record))
      result = heldArguments(special->getTemplateArgs().asArray(), userRecords);
    const RecordDecl *definition = record->getDefinition();
    if (!definition)
      return result;
    if (const auto *cxx = dyn_cast<CXXRecordDecl>(definition))
      for (const CXXBaseSpecifier &base : cxx->bases())
        result = either(result, inner(base.getType()));
    for (const FieldDecl *field : definition->fields())
      result = either(result, inner(field->getType()));
    return result;
  }

  ASTContext &context_;
  const SourceManager &sources_;
  llvm::DenseMap<const Type *, FloatKind> heldAll_, heldForeign_;
  llvm::DenseMap<void *, Finding> foundDeclared_, foundUsed_;
};

bool isPlainDoubleKeyword(TypeLoc loc) {
  if (auto builtin = loc.getAs<BuiltinTypeLoc>())
    return builtin.getTypePtr()->getKind() == BuiltinType::Double;
  return false;
}

// The expression below the implicit conversions and constructions that turn
// an argument into what a call or construction takes.
const Expr *beforeConversion(const Expr *e) {
  return e ? e->IgnoreImplicit() : nullptr;
}

class RulesVisitor : public RecursiveASTVisitor<RulesVisitor> {
public:
  RulesVisitor(ASTContext &context, const RuleOptions &options,
               SourceFacts &facts)
      : context_(context), sources_(context.getSourceManager()),
        diags_(context.getDiagnostics()), ids_(diags_), options_(options),
        facts_(facts), types_(context) {}

  // System headers (the standard library, GLM, trax.hpp) are not the user's
  // code: nothing in them is checked, so their bodies are not walked.
  bool TraverseDecl(Decl *decl) {
    if (decl && !isa<TranslationUnitDecl>(decl)) {
      SourceLocation loc = decl->getLocation();
      if (loc.isValid() &&
          sources_.isInSystemHeader(sources_.getExpansionLoc(loc)))
        return true;
    }
    return RecursiveASTVisitor::TraverseDecl(decl);
  }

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

  // Expressions that bring a double into the user's code themselves: a
  // call, a temporary of a written type, a variable of a system header.
  // Reported once, at the outermost such expression; what is inside it (the
  // arguments' conversions, its template arguments) is not reported again.
  bool VisitExpr(Expr *e) {
    checkExpression(e);
    return true;
  }

  bool VisitLambdaExpr(LambdaExpr *lambda) {
    // The call operator is not a declaration the traversal visits: check an
    // explicit result type here.
    if (!lambda->hasExplicitResultType())
      return true;
    TypeSourceInfo *info = lambda->getCallOperator()->getTypeSourceInfo();
    auto proto = info ? info->getTypeLoc().getAsAdjusted<FunctionProtoTypeLoc>()
                      : FunctionProtoTypeLoc();
    if (proto && inUserCode(proto.getReturnLoc().getBeginLoc()) &&
        reportDeclaredType(lambda->getCallOperator(),
                           lambda->getCallOperator()->getReturnType(),
                           "return type of", proto.getReturnLoc(), "lambda"))
      markReturnValues(lambda->getBody());
    return true;
  }

  bool TraverseTemplateArgumentLoc(const TemplateArgumentLoc &arg) {
    if (arg.getArgument().getKind() == TemplateArgument::Type)
      if (TypeSourceInfo *info = arg.getTypeSourceInfo())
        checkWrittenType(info->getTypeLoc(), ids_.doubleTemplateArgument);
    return RecursiveASTVisitor::TraverseTemplateArgumentLoc(arg);
  }

  bool VisitCXXRecordDecl(CXXRecordDecl *record) {
    if (!record->isThisDeclarationADefinition() || record->isImplicit() ||
        !inUserCode(record->getLocation()))
      return true;
    for (const CXXBaseSpecifier &base : record->bases())
      if (TypeSourceInfo *info = base.getTypeSourceInfo())
        checkWrittenType(info->getTypeLoc(), ids_.doubleBase);
    return true;
  }

  bool VisitTypedefNameDecl(TypedefNameDecl *alias) {
    if (alias->isImplicit() || !inUserCode(alias->getLocation()))
      return true;
    TypeSourceInfo *info = alias->getTypeSourceInfo();
    if (!info)
      return true;
    TypeLoc typeLoc = info->getTypeLoc();
    Finding found = types_.find(alias->getUnderlyingType(), /*declared=*/true);
    if (!reportable(found) || insideReported(typeLoc.getBeginLoc()))
      return true;
    auto builder = diags_.Report(typeLoc.getBeginLoc(), ids_.doubleAlias);
    builder << alias->getName() << alias->getUnderlyingType()
            << reasonIndex(found) << typeLoc.getSourceRange();
    addFloatFixIt(builder, typeLoc);
    markReported(typeLoc.getSourceRange());
    return true;
  }

  bool VisitDeclaratorDecl(DeclaratorDecl *decl) {
    if (decl->isImplicit() || !inUserCode(decl->getLocation()))
      return true;
    if (isa<FunctionDecl>(decl)) {
      auto *function = cast<FunctionDecl>(decl);
      checkFunction(function);
      if (reportDeclaredType(decl, function->getDeclaredReturnType(),
                             "return type of",
                             function->getFunctionTypeLoc()
                                 ? function->getFunctionTypeLoc().getReturnLoc()
                                 : TypeLoc()))
        markReturnValues(function->getBody());
      return true;
    }
    const char *what = isa<ParmVarDecl>(decl) ? "parameter"
                       : isa<FieldDecl>(decl) ? "field"
                                              : "variable";
    TypeLoc typeLoc = decl->getTypeSourceInfo()
                          ? decl->getTypeSourceInfo()->getTypeLoc()
                          : TypeLoc();
    reportDeclaredType(decl, decl->getType(), what, typeLoc);
    if (auto *var = dyn_cast<VarDecl>(decl)) {
      if (var->getTLSKind() != VarDecl::TLS_None)
        reportThreadLocal(var);
      else
        checkMutableGlobal(var);
    }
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
    checkVariadicPromotions(call);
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

  // What has been reported covers what is written inside it: the argument
  // conversions of a reported call, the template arguments of a reported
  // declaration's type. Kept as source ranges (errors are few).
  void markReported(SourceRange range,
                    std::vector<SourceRange> *ranges = nullptr) {
    CharSourceRange expanded = sources_.getExpansionRange(range);
    if (expanded.getBegin().isValid() && expanded.getEnd().isValid())
      (ranges ? *ranges : reported_).push_back(expanded.getAsRange());
  }
  bool insideReported(SourceLocation loc) const {
    return inside(reported_, loc);
  }
  bool inside(const std::vector<SourceRange> &ranges,
              SourceLocation loc) const {
    if (ranges.empty() || loc.isInvalid())
      return false;
    SourceLocation at = sources_.getExpansionLoc(loc);
    for (const SourceRange &r : ranges)
      if (!sources_.isBeforeInTranslationUnit(at, r.getBegin()) &&
          !sources_.isBeforeInTranslationUnit(r.getEnd(), at))
        return true;
    return false;
  }

  template <class Builder> void addFloatFixIt(Builder &builder, TypeLoc loc) {
    if (loc && isPlainDoubleKeyword(loc) && !loc.getBeginLoc().isMacroID())
      builder << FixItHint::CreateReplacement(loc.getSourceRange(), "float");
  }

  // A type the user wrote as a template argument or a base class.
  void checkWrittenType(TypeLoc typeLoc, unsigned diagnostic) {
    SourceLocation loc = typeLoc.getBeginLoc();
    if (!inUserCode(loc))
      return;
    Finding found = types_.find(typeLoc.getType(), /*declared=*/true);
    if (!reportable(found) || insideReported(loc))
      return;
    auto builder = diags_.Report(loc, diagnostic);
    builder << typeLoc.getType() << reasonIndex(found)
            << typeLoc.getSourceRange();
    addFloatFixIt(builder, typeLoc);
    markReported(typeLoc.getSourceRange());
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
    // To the user's alias of double (`Real x = 1;`): the alias is reported.
    if (types_.find(to, /*declared=*/false) == Finding::Covered)
      return true;
    // The argument of a reported call or temporary, or the initializer of a
    // reported variable: fixing that fixes the conversion.
    if (insideReported(cast->getExprLoc()) ||
        inside(initializersReported_, cast->getExprLoc()))
      return true;
    diags_.Report(cast->getExprLoc(), ids_.doubleConversion)
        << (isExplicit ? 1 : 0) << from << to
        << cast->getSubExpr()->getSourceRange();
    return true;
  }

  // A float passed through C's `...` becomes a double, a conversion the
  // user did not write: say so at the argument, instead of the plain
  // conversion error.
  void checkVariadicPromotions(CallExpr *call) {
    const FunctionDecl *callee = call->getDirectCallee();
    if (!callee || !callee->isVariadic())
      return;
    for (unsigned i = callee->getNumParams(); i < call->getNumArgs(); ++i) {
      const auto *promotion = dyn_cast<ImplicitCastExpr>(call->getArg(i));
      if (!promotion || promotion->getCastKind() != CK_FloatingCast ||
          doubleIn(promotion->getType()) == FloatKind::None ||
          doubleIn(promotion->getSubExpr()->getType()) != FloatKind::None ||
          !inUserCode(promotion->getExprLoc()) ||
          insideReported(promotion->getExprLoc()))
        continue;
      diags_.Report(promotion->getExprLoc(), ids_.variadicPromotion)
          << qualifiedName(callee) << promotion->getSourceRange();
      markReported(promotion->getSourceRange());
    }
  }

  // Whether an operand explains a double result (the double came in with
  // it and is reported where it comes from).
  bool operandHoldsDouble(const Expr *operand) {
    const Expr *e = beforeConversion(operand);
    // Values that come with no source of their own: a default argument, a
    // value-initialised member.
    if (!e ||
        isa<CXXDefaultArgExpr, CXXDefaultInitExpr, ImplicitValueInitExpr>(e))
      return false;
    if (const auto *construct = dyn_cast<CXXConstructExpr>(e);
        construct && !isa<CXXTemporaryObjectExpr>(construct))
      return llvm::any_of(construct->arguments(),
                          [&](const Expr *a) { return operandHoldsDouble(a); });
    if (const auto *list = dyn_cast<InitListExpr>(e))
      return llvm::any_of(list->inits(),
                          [&](const Expr *a) { return operandHoldsDouble(a); });
    return types_.holdsAny(e->getType());
  }

  // Whether the arguments choose which function a call runs: a template, or
  // a name with several overloads.
  bool choosesByArguments(const CallExpr *call, const NamedDecl *named) const {
    const FunctionDecl *callee = call->getDirectCallee();
    if (callee->isTemplateInstantiation() || callee->getPrimaryTemplate())
      return true;
    if (const auto *ref =
            dyn_cast<DeclRefExpr>(call->getCallee()->IgnoreParenImpCasts()))
      named = ref->getFoundDecl();
    int versions = 0;
    for (const NamedDecl *candidate :
         named->getDeclContext()->getRedeclContext()->lookup(
             callee->getDeclName()))
      if (isa<FunctionDecl, FunctionTemplateDecl>(
              candidate->getUnderlyingDecl()) &&
          ++versions > 1)
        return true;
    return false;
  }

  // A declaration of the user's whose type the declaration rule checked.
  bool checkedWhereDeclared(const Decl *decl) const {
    if (!types_.isUserDecl(decl))
      return false;
    if (const auto *function = dyn_cast<FunctionDecl>(decl))
      return !function->isTemplateInstantiation() &&
             !function->getTemplateInstantiationPattern();
    if (const auto *var = dyn_cast<VarDecl>(decl))
      return !var->getTemplateInstantiationPattern();
    return true;
  }

  void checkExpression(Expr *e) {
    enum Kind { NotASource, Call, Temporary, Value } kind = NotASource;
    const NamedDecl *named = nullptr;
    bool explained = false;
    if (auto *call = dyn_cast<CallExpr>(e)) {
      const FunctionDecl *callee = call->getDirectCallee();
      if (!callee || checkedWhereDeclared(callee))
        return;
      kind = Call;
      named = callee;
    } else if (auto *ref = dyn_cast<DeclRefExpr>(e)) {
      const ValueDecl *decl = ref->getDecl();
      if (isa<FunctionDecl, EnumConstantDecl>(decl) ||
          checkedWhereDeclared(decl))
        return;
      kind = Value;
      named = ref->getFoundDecl();
    } else if (auto *member = dyn_cast<MemberExpr>(e)) {
      // A field's double is its object's; a static member is a variable.
      const auto *var = dyn_cast<VarDecl>(member->getMemberDecl());
      if (!var || checkedWhereDeclared(var))
        return;
      kind = Value;
      named = var;
    } else if (isa<CXXTemporaryObjectExpr, CXXScalarValueInitExpr,
                   CompoundLiteralExpr>(e)) {
      kind = Temporary;
    } else if (auto *cast = dyn_cast<ExplicitCastExpr>(e)) {
      // Arithmetic casts are the conversion rule's.
      QualType from = cast->getSubExpr()->IgnoreImpCasts()->getType();
      if (cast->getType()->isArithmeticType() && from->isArithmeticType())
        return;
      kind = Temporary;
    } else {
      return;
    }
    SourceLocation loc =
        isa<CXXMemberCallExpr, CXXOperatorCallExpr>(e) || kind == Value
            ? e->getExprLoc()
            : e->getBeginLoc();
    if (!inUserCode(loc))
      return;
    Finding found = types_.find(e->getType(), /*declared=*/false);
    if (!reportable(found))
      return;
    if (auto *call = dyn_cast<CallExpr>(e)) {
      // From the object (`dv.length()`), or an argument chose the double
      // version of an overloaded or template function (std::sqrt(2.0),
      // glm::dot on dvec3s). A function with one version returns its double
      // whatever it is given: C's sqrt(2.0) is the call's error and the
      // literal's.
      if (auto *member = dyn_cast<CXXMemberCallExpr>(call))
        explained = operandHoldsDouble(member->getImplicitObjectArgument());
      if (!explained && choosesByArguments(call, named))
        explained = llvm::any_of(call->arguments(), [&](const Expr *a) {
          return operandHoldsDouble(a);
        });
    } else if (auto *member = dyn_cast<MemberExpr>(e)) {
      explained = operandHoldsDouble(member->getBase());
    }
    // A temporary's type is written here (glm::dvec3(1.0)): always its own
    // error, whatever its arguments are.
    if (explained || insideReported(loc))
      return;
    if (kind == Call)
      reportCall(cast<CallExpr>(e), loc, found);
    else if (kind == Value)
      diags_.Report(loc, ids_.doubleValue)
          << 1 << qualifiedName(named) << e->getType() << reasonIndex(found)
          << e->getSourceRange();
    else
      diags_.Report(loc, ids_.doubleValue)
          << 0 << "" << e->getType() << reasonIndex(found)
          << e->getSourceRange();
    markReported(e->getSourceRange());
  }

  std::string qualifiedName(const NamedDecl *decl) const {
    std::string name;
    llvm::raw_string_ostream out(name);
    decl->printQualifiedName(out, context_.getPrintingPolicy());
    return name;
  }

  // A call of a function that returns a double, with the float version
  // (sqrt -> sqrtf, std::pow -> powf) as a fix-it where one is declared
  // next to it.
  void reportCall(CallExpr *call, SourceLocation loc, Finding found) {
    const FunctionDecl *callee = call->getDirectCallee();
    const NamedDecl *named = callee;
    const DeclRefExpr *ref =
        dyn_cast<DeclRefExpr>(call->getCallee()->IgnoreParenImpCasts());
    if (ref)
      named = ref->getFoundDecl(); // std::pow rather than std::__math::pow
    std::string floatName;
    if (ref && callee->getIdentifier() && !isa<CXXOperatorCallExpr>(call) &&
        found == Finding::Double) {
      std::string candidate = (callee->getName() + "f").str();
      const DeclContext *scope = named->getDeclContext()->getRedeclContext();
      if (!scope->lookup(&context_.Idents.get(candidate)).empty())
        floatName = candidate;
    }
    bool integerArgument =
        callee->isTemplateInstantiation() &&
        llvm::any_of(call->arguments(), [](const Expr *a) {
          return beforeConversion(a)->getType()->isIntegralOrEnumerationType();
        });
    unsigned advice = floatName.empty() ? 0 : integerArgument ? 2 : 1;
    auto builder = diags_.Report(loc, ids_.doubleCall);
    // A double from a library's typedef (`__promote<float, int>::type`)
    // reads better as 'double'.
    QualType shown = call->getType();
    if (shown->isBuiltinType())
      shown = shown.getCanonicalType();
    builder << qualifiedName(named) << shown << advice << floatName
            << reasonIndex(found) << call->getSourceRange();
    if (!floatName.empty()) {
      SourceLocation nameLoc = ref->getNameInfo().getLoc();
      if (nameLoc.isValid() && !nameLoc.isMacroID())
        builder << FixItHint::CreateReplacement(SourceRange(nameLoc, nameLoc),
                                                floatName);
    }
  }

  // Returns whether it reported.
  bool reportDeclaredType(NamedDecl *decl, QualType type, const char *what,
                          TypeLoc typeLoc, const char *name = nullptr) {
    Finding found = types_.find(type, /*declared=*/true);
    if (!reportable(found))
      return false;
    SourceLocation loc = typeLoc ? typeLoc.getBeginLoc() : decl->getLocation();
    if (loc.isInvalid())
      loc = decl->getLocation();
    // Inside a reported type: the parameter of a reported function pointer.
    if (insideReported(loc))
      return false;
    std::string declName = name ? std::string(name)
                           : decl->getDeclName().isIdentifier()
                               ? decl->getName().str()
                               : decl->getNameAsString();
    auto builder = diags_.Report(loc, ids_.doubleType);
    builder << what << declName << type << reasonIndex(found);
    if (typeLoc)
      builder << typeLoc.getSourceRange();
    addFloatFixIt(builder, typeLoc);
    if (typeLoc)
      markReported(typeLoc.getSourceRange());
    const Expr *init = nullptr;
    if (const auto *var = dyn_cast<VarDecl>(decl))
      init = var->getInit();
    else if (const auto *field = dyn_cast<FieldDecl>(decl))
      init = field->getInClassInitializer();
    if (init)
      markReported(init->getSourceRange(), &initializersReported_);
    return true;
  }

  // The returned values of a function whose return type was reported: their
  // conversions to double are the return type's.
  void markReturnValues(Stmt *body) {
    llvm::SmallVector<Stmt *, 32> work;
    if (body)
      work.push_back(body);
    while (!work.empty()) {
      Stmt *s = work.pop_back_val();
      if (auto *ret = dyn_cast<ReturnStmt>(s)) {
        if (Expr *value = ret->getRetValue())
          markReported(value->getSourceRange(), &initializersReported_);
        continue;
      }
      if (isa<LambdaExpr>(s))
        continue; // its returns are its own
      for (Stmt *child : s->children())
        if (child)
          work.push_back(child);
    }
  }

  // The thread_local (or _Thread_local, __thread) keyword of `var`.
  std::optional<Token> threadLocalKeyword(const VarDecl *var) const {
    SourceLocation at = var->getBeginLoc(), end = var->getLocation();
    const LangOptions &lang = context_.getLangOpts();
    for (int i = 0; i < 16 && at.isValid() && at.isFileID() &&
                    sources_.isBeforeInTranslationUnit(at, end);
         ++i) {
      Token token;
      if (Lexer::getRawToken(at, token, sources_, lang,
                             /*IgnoreWhiteSpace=*/true))
        return std::nullopt;
      if (token.is(tok::raw_identifier)) {
        llvm::StringRef text = token.getRawIdentifier();
        if (text == "thread_local" || text == "_Thread_local" ||
            text == "__thread")
          return token;
      }
      at = token.getEndLoc();
    }
    return std::nullopt;
  }

  void reportThreadLocal(VarDecl *var) {
    std::optional<Token> keyword = threadLocalKeyword(var);
    std::string spelling =
        keyword ? keyword->getRawIdentifier().str() : "thread_local";
    auto builder = diags_.Report(var->getLocation(), ids_.threadLocal);
    builder << var->getName() << spelling;
    if (!keyword)
      return;
    // Remove the keyword and the blank after it.
    SourceLocation end = keyword->getEndLoc();
    bool invalid = false;
    const char *after = sources_.getCharacterData(end, &invalid);
    if (!invalid && (*after == ' ' || *after == '\t'))
      end = end.getLocWithOffset(1);
    builder << FixItHint::CreateRemoval(
        CharSourceRange::getCharRange(keyword->getLocation(), end));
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
  DoubleTypes types_;
  std::vector<SourceRange> reported_;
  // Initializers of reported declarations: their conversions to double are
  // the declaration's (`double d = x;`), their calls and literals are not.
  std::vector<SourceRange> initializersReported_;
  FunctionDecl *mainFunction_ = nullptr;
};

// clang's own errors for exceptions and RTTI (trax-cc compiles with
// -fno-exceptions -fno-rtti) blame a flag the user never gave; these say
// what TRaX lacks instead, at the same place. Everything else passes through.
class TraxWording : public DiagnosticConsumer {
public:
  TraxWording(DiagnosticConsumer *next,
              std::unique_ptr<DiagnosticConsumer> owned)
      : next_(next), owned_(std::move(owned)) {}

  void BeginSourceFile(const LangOptions &lang,
                       const Preprocessor *pp) override {
    next_->BeginSourceFile(lang, pp);
  }
  void EndSourceFile() override { next_->EndSourceFile(); }
  void finish() override { next_->finish(); }
  void clear() override {
    DiagnosticConsumer::clear();
    next_->clear();
  }
  bool IncludeInDiagnosticCounts() const override {
    return next_->IncludeInDiagnosticCounts();
  }

  void HandleDiagnostic(DiagnosticsEngine::Level level,
                        const Diagnostic &info) override {
    DiagnosticConsumer::HandleDiagnostic(level, info); // the counts
    std::string text = traxText(info);
    if (text.empty()) {
      next_->HandleDiagnostic(level, info);
      return;
    }
    Diagnostic reworded(info.getDiags(), text);
    next_->HandleDiagnostic(level, reworded);
  }

private:
  static std::string traxText(const Diagnostic &info) {
    // The wording of the refused <typeinfo> and <exception>
    // (RefusedHeaders.cpp).
    const char *noRtti = "': TRaX has no run-time type information; use "
                         "virtual functions or a type tag";
    switch (info.getID()) {
    case diag::err_exceptions_disabled:
      return "'" +
             std::string(info.getArgKind(0) == DiagnosticsEngine::ak_std_string
                             ? info.getArgStdStr(0)
                             : info.getArgCStr(0)) +
             "': TRaX has no exceptions; return an error value or "
             "std::optional";
    case diag::err_no_dynamic_cast_with_fno_rtti:
      return std::string("'dynamic_cast") + noRtti;
    case diag::err_no_typeid_with_fno_rtti:
    case diag::err_need_header_before_typeid:
      return std::string("'typeid") + noRtti;
    default:
      return {};
    }
  }

  DiagnosticConsumer *next_;
  std::unique_ptr<DiagnosticConsumer> owned_;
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
createTraxRulesConsumer(clang::CompilerInstance &compiler,
                        const RuleOptions &options, SourceFacts &facts) {
  clang::DiagnosticsEngine &diags = compiler.getDiagnostics();
  clang::DiagnosticConsumer *next = diags.getClient();
  std::unique_ptr<clang::DiagnosticConsumer> owned = diags.takeClient();
  diags.setClient(new TraxWording(next, std::move(owned)),
                  /*ShouldOwnClient=*/true);
  return std::make_unique<RulesConsumer>(options, facts);
}

} // namespace trax::driver
