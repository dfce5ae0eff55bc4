#include "formats/vrml/vrml_parser.h"

#include "formats/load_error.h"

#include <map>
#include <string>
#include <unordered_map>

namespace facet::vrml {

namespace {

// Field names of the standard nodes: ISO/IEC 14772-1 (VRML97) chapter 6, and the VRML 1.0
// specification (1996) section "Nodes". Used only to warn about unknown fields; values are
// parsed by syntax either way.
const std::map<std::string_view, std::string_view, std::less<>>& knownV2() {
    static const std::map<std::string_view, std::string_view, std::less<>> table = {
        {"Anchor",
         "addChildren removeChildren children description parameter url bboxCenter bboxSize"},
        {"Appearance", "material texture textureTransform"},
        {"AudioClip", "description loop pitch startTime stopTime url"},
        {"Background", "groundAngle groundColor backUrl bottomUrl frontUrl leftUrl rightUrl topUrl "
                       "skyAngle skyColor"},
        {"Billboard", "addChildren removeChildren axisOfRotation children bboxCenter bboxSize"},
        {"Box", "size"},
        {"Collision", "addChildren removeChildren children collide bboxCenter bboxSize proxy"},
        {"Color", "color"},
        {"ColorInterpolator", "key keyValue"},
        {"Cone", "bottomRadius height side bottom"},
        {"Coordinate", "point"},
        {"CoordinateInterpolator", "key keyValue"},
        {"Cylinder", "bottom height radius side top"},
        {"CylinderSensor", "autoOffset diskAngle enabled maxAngle minAngle offset"},
        {"DirectionalLight", "ambientIntensity color direction intensity on"},
        {"ElevationGrid", "color normal texCoord height ccw colorPerVertex creaseAngle "
                          "normalPerVertex solid xDimension xSpacing zDimension zSpacing"},
        {"Extrusion",
         "beginCap ccw convex creaseAngle crossSection endCap orientation scale solid spine"},
        {"Fog", "color fogType visibilityRange"},
        {"FontStyle",
         "family horizontal justify language leftToRight size spacing style topToBottom"},
        {"Group", "addChildren removeChildren children bboxCenter bboxSize"},
        {"ImageTexture", "url repeatS repeatT"},
        {"IndexedFaceSet",
         "color coord normal texCoord ccw colorIndex colorPerVertex convex coordIndex creaseAngle "
         "normalIndex normalPerVertex solid texCoordIndex"},
        {"IndexedLineSet", "color coord colorIndex colorPerVertex coordIndex"},
        {"Inline", "url bboxCenter bboxSize"},
        {"LOD", "level center range"},
        {"Material",
         "ambientIntensity diffuseColor emissiveColor shininess specularColor transparency"},
        {"MovieTexture", "loop speed startTime stopTime url repeatS repeatT"},
        {"NavigationInfo", "avatarSize headlight speed type visibilityLimit"},
        {"Normal", "vector"},
        {"NormalInterpolator", "key keyValue"},
        {"OrientationInterpolator", "key keyValue"},
        {"PixelTexture", "image repeatS repeatT"},
        {"PlaneSensor", "autoOffset enabled maxPosition minPosition offset"},
        {"PointLight", "ambientIntensity attenuation color intensity location on radius"},
        {"PointSet", "color coord"},
        {"PositionInterpolator", "key keyValue"},
        {"ProximitySensor", "center size enabled"},
        {"ScalarInterpolator", "key keyValue"},
        {"Script", "url directOutput mustEvaluate"},
        {"Shape", "appearance geometry"},
        {"Sound", "direction intensity location maxBack maxFront minBack minFront priority source "
                  "spatialize"},
        {"Sphere", "radius"},
        {"SphereSensor", "autoOffset enabled offset"},
        {"SpotLight", "ambientIntensity attenuation beamWidth color cutOffAngle direction "
                      "intensity location on radius"},
        {"Switch", "choice whichChoice"},
        {"Text", "string fontStyle length maxExtent"},
        {"TextureCoordinate", "point"},
        {"TextureTransform", "center rotation scale translation"},
        {"TimeSensor", "cycleInterval enabled loop startTime stopTime cycleTime isActive time"},
        {"TouchSensor", "enabled isActive isOver touchTime"},
        {"Transform", "addChildren removeChildren center children rotation scale scaleOrientation "
                      "translation bboxCenter bboxSize"},
        {"Viewpoint", "fieldOfView jump orientation position description"},
        {"VisibilitySensor", "center enabled size"},
        {"WorldInfo", "info title"},
    };
    return table;
}

const std::map<std::string_view, std::string_view, std::less<>>& knownV1() {
    static const std::map<std::string_view, std::string_view, std::less<>> table = {
        {"AsciiText", "string spacing justification width"},
        {"Cone", "parts bottomRadius height"},
        {"Coordinate3", "point"},
        {"Cube", "width height depth"},
        {"Cylinder", "parts radius height"},
        {"DirectionalLight", "on intensity color direction"},
        {"FontStyle", "size family style"},
        {"Group", ""},
        {"IndexedFaceSet", "coordIndex materialIndex normalIndex textureCoordIndex"},
        {"IndexedLineSet", "coordIndex materialIndex normalIndex textureCoordIndex"},
        {"Info", "string"},
        {"LOD", "range center"},
        {"Material",
         "ambientColor diffuseColor specularColor emissiveColor shininess transparency"},
        {"MaterialBinding", "value"},
        {"MatrixTransform", "matrix"},
        {"Normal", "vector"},
        {"NormalBinding", "value"},
        {"OrthographicCamera", "position orientation focalDistance height"},
        {"PerspectiveCamera", "position orientation focalDistance heightAngle"},
        {"PointLight", "on intensity color location"},
        {"PointSet", "startIndex numPoints"},
        {"Rotation", "rotation"},
        {"Scale", "scaleFactor"},
        {"Separator", "renderCulling"},
        {"ShapeHints", "vertexOrdering shapeType faceType creaseAngle"},
        {"Sphere", "radius"},
        {"SpotLight", "on intensity color location direction dropOffRate cutOffAngle"},
        {"Switch", "whichChild"},
        {"Texture2", "filename image wrapS wrapT"},
        {"Texture2Transform", "translation rotation scaleFactor center"},
        {"TextureCoordinate2", "point"},
        {"Transform", "translation rotation scaleFactor scaleOrientation center"},
        {"TransformSeparator", ""},
        {"Translation", "translation"},
        {"WWWAnchor", "name description map"},
        {"WWWInline", "name bboxSize bboxCenter"},
    };
    return table;
}

bool hasWord(std::string_view list, std::string_view word) {
    std::size_t pos = 0;
    while (pos < list.size()) {
        std::size_t end = list.find(' ', pos);
        if (end == std::string_view::npos) end = list.size();
        if (list.substr(pos, end - pos) == word) return true;
        pos = end + 1;
    }
    return false;
}

struct InterfaceField {
    std::string kind; // field, exposedField, eventIn, eventOut
    std::string name;
    Value defaultValue;
};

struct Proto {
    std::string name;
    std::vector<InterfaceField> interface;
    std::vector<NodePtr> body;
    bool external = false;

    const InterfaceField* find(std::string_view n) const {
        for (const InterfaceField& f : interface)
            if (f.name == n) return &f;
        return nullptr;
    }
};

class Parser {
public:
    Parser(std::string_view data, const std::string& name, std::vector<std::string>& warnings,
           const ParseLimits& limits, Version version)
        : tokenizer_(data, version), name_(name), warnings_(warnings), limits_(limits),
          version_(version) {
        next_ = tokenizer_.next();
        advance(); // cur_ = first token (string contents copied), next_ = second
        protoScopes_.emplace_back();
        defScopes_.emplace_back();
    }

    std::vector<NodePtr> parseFile() {
        std::vector<NodePtr> roots;
        while (cur_.kind != TokenKind::End) {
            if (version_ == Version::V2 && statement()) continue;
            NodePtr node = parseNode(0);
            if (node) roots.push_back(std::move(node));
        }
        return roots;
    }

private:
    // --- tokens ---------------------------------------------------------------------------
    void advance() {
        consumedEnd_ = cur_.end;
        cur_ = next_;
        holdString();
        next_ = tokenizer_.next();
    }
    // The string contents of cur_ live in the tokenizer's scratch, which next() reuses: keep a
    // copy before scanning on.
    void holdString() {
        if (cur_.kind == TokenKind::String) {
            held_ = std::string(cur_.text);
            cur_.text = held_;
        }
    }
    // cur_ is a valid number (already stored in `out`) and next_ one too: stores next_ and
    // the plain numbers after it straight from the text (Tokenizer::appendNumbers), then
    // continues with the tokens after the run, as if advance() had been called for each.
    void numberRun(std::vector<double>& out) {
        if (out.size() < limits_.maxNumbersPerValue) out.push_back(next_.number);
        consumedEnd_ = next_.end;
        if (std::size_t end = tokenizer_.appendNumbers(out, limits_.maxNumbersPerValue))
            consumedEnd_ = end;
        cur_ = tokenizer_.next();
        holdString();
        next_ = tokenizer_.next();
    }

    [[noreturn]] void fail(const Token& at, const std::string& message) const {
        throw LoadError(name_, SourcePlace{at.line, at.column, std::nullopt}, message);
    }
    [[noreturn]] void expected(const std::string& what) const {
        fail(cur_, "expected " + what + ", got " + describe(cur_));
    }
    void warn(std::uint32_t line, std::uint32_t column, const std::string& message) {
        warnings_.push_back(formatWarning(name_, line, column, message));
    }

    bool isWord(std::string_view w) const {
        return cur_.kind == TokenKind::Identifier && cur_.text == w;
    }
    std::string identifier(const char* what) {
        if (cur_.kind != TokenKind::Identifier) expected(what);
        std::string s(cur_.text);
        advance();
        return s;
    }
    void expect(TokenKind kind, const std::string& what) {
        if (cur_.kind != kind) expected(what);
        advance();
    }
    void enter(int depth) const {
        if (depth > limits_.maxDepth)
            fail(cur_, "nesting deeper than " + std::to_string(limits_.maxDepth) + " levels");
    }

    // --- statements (VRML97) ----------------------------------------------------------------
    // PROTO, EXTERNPROTO or ROUTE at cur_: parses it and returns true.
    bool statement() {
        if (isWord("PROTO")) {
            protoStatement(false);
            return true;
        }
        if (isWord("EXTERNPROTO")) {
            protoStatement(true);
            return true;
        }
        if (isWord("ROUTE")) {
            advance();
            identifier("a node name after ROUTE");
            expect(TokenKind::Period, "'.'");
            identifier("an eventOut name");
            if (!isWord("TO")) expected("'TO'");
            advance();
            identifier("a node name after TO");
            expect(TokenKind::Period, "'.'");
            identifier("an eventIn name");
            return true;
        }
        return false;
    }

    void protoStatement(bool external) {
        Token start = cur_;
        advance();
        auto proto = std::make_shared<Proto>();
        proto->name = identifier("a PROTO name");
        proto->external = external;
        expect(TokenKind::LBracket, "'['");
        while (cur_.kind != TokenKind::RBracket) {
            InterfaceField f;
            if (!(isWord("field") || isWord("exposedField") || isWord("eventIn") ||
                  isWord("eventOut")))
                expected("'field', 'exposedField', 'eventIn', 'eventOut' or ']'");
            f.kind = std::string(cur_.text);
            advance();
            identifier("a field type");
            f.name = identifier("a field name");
            if (!external && (f.kind == "field" || f.kind == "exposedField"))
                f.defaultValue = parseValue(1);
            proto->interface.push_back(std::move(f));
        }
        advance();
        if (external) {
            Value url = parseValue(1);
            std::string where = url.strings.empty() ? "" : " (" + url.strings[0] + ")";
            warn(start.line, start.column,
                 "EXTERNPROTO " + proto->name + where +
                     " is not loaded: its instances are skipped");
        } else {
            expect(TokenKind::LBrace, "'{' to open the PROTO body");
            protoScopes_.emplace_back();
            defScopes_.emplace_back();
            protoDepth_++;
            while (cur_.kind != TokenKind::RBrace) {
                if (cur_.kind == TokenKind::End) expected("'}' to close the PROTO body");
                if (statement()) continue;
                NodePtr node = parseNode(1);
                if (node) proto->body.push_back(std::move(node));
            }
            protoDepth_--;
            advance();
            protoScopes_.pop_back();
            defScopes_.pop_back();
        }
        protoScopes_.back()[proto->name] = proto;
    }

    // Shared ownership: a PROTO statement inside an instance's body may redefine the very PROTO
    // being instantiated (found by fuzzing), which must not free it under the caller.
    std::shared_ptr<const Proto> findProto(std::string_view type) const {
        for (auto scope = protoScopes_.rbegin(); scope != protoScopes_.rend(); ++scope) {
            auto it = scope->find(std::string(type));
            if (it != scope->end()) return it->second;
        }
        return nullptr;
    }

    // --- nodes ----------------------------------------------------------------------------
    // A node statement at cur_: DEF name Node, USE name, NULL, or Node. nullptr: nothing there.
    NodePtr parseNode(int depth) {
        enter(depth);
        if (isWord("DEF")) {
            advance();
            std::string defName = identifier("a name after DEF");
            NodePtr node = parseNodeBody(depth);
            if (node) node->defName = defName;
            defScopes_.back()[defName] = node;
            return node;
        }
        if (isWord("USE")) {
            Token at = cur_;
            advance();
            std::string useName = identifier("a name after USE");
            auto& scope = defScopes_.back();
            auto it = scope.find(useName);
            if (it == scope.end()) {
                warn(at.line, at.column, "USE " + useName + ": no node was DEF'd with that name");
                return nullptr;
            }
            return it->second;
        }
        if (isWord("NULL")) {
            advance();
            return nullptr;
        }
        return parseNodeBody(depth);
    }

    NodePtr parseNodeBody(int depth) {
        if (cur_.kind != TokenKind::Identifier) expected("a node type name");
        auto node = std::make_shared<Node>();
        node->type = std::string(cur_.text);
        node->line = cur_.line;
        node->column = cur_.column;
        advance();
        expect(TokenKind::LBrace, "'{' after the node type '" + node->type + "'");
        const std::shared_ptr<const Proto> proto =
            version_ == Version::V2 ? findProto(node->type) : nullptr;
        const auto& table = version_ == Version::V2 ? knownV2() : knownV1();
        auto known = table.find(node->type);
        if (!proto && known == table.end())
            warn(node->line, node->column, "unknown node type '" + node->type + "' skipped");
        while (cur_.kind != TokenKind::RBrace) {
            if (cur_.kind == TokenKind::End) expected("'}' to close " + node->type);
            if (cur_.kind != TokenKind::Identifier) expected("a field name or '}'");
            if (version_ == Version::V1) {
                if (next_.kind == TokenKind::LBrace || isWord("DEF") || isWord("USE")) {
                    NodePtr child = parseNode(depth + 1);
                    if (child) node->children.push_back(std::move(child));
                    continue;
                }
            } else {
                if (statement()) continue;
                if (isWord("eventIn") || isWord("eventOut") || isWord("field") ||
                    isWord("exposedField")) {
                    // Script (and other) interface declarations: kind type name [value]
                    bool hasValue = !(isWord("eventIn") || isWord("eventOut"));
                    advance();
                    identifier("a field type");
                    std::string fieldName = identifier("a field name");
                    if (cur_.kind == TokenKind::Identifier && isWord("IS")) {
                        advance();
                        identifier("an interface field name after IS");
                    } else if (hasValue) {
                        Value v = parseValue(depth + 1);
                        node->fields.push_back({fieldName, std::move(v)});
                    }
                    continue;
                }
            }
            Token fieldToken = cur_;
            std::string fieldName(cur_.text);
            advance();
            Value value = parseValue(depth + 1);
            bool knownField = true;
            if (proto)
                knownField = proto->find(fieldName) != nullptr;
            else if (known != table.end())
                knownField = hasWord(known->second, fieldName) || fieldName.starts_with("set_") ||
                             fieldName.ends_with("_changed") || node->type == "Script" ||
                             (version_ == Version::V1 && fieldName == "fields");
            if (!knownField)
                warn(fieldToken.line, fieldToken.column,
                     "unknown field '" + fieldName + "' of " + node->type + " ignored");
            node->fields.push_back({std::move(fieldName), std::move(value)});
        }
        advance();
        if (proto) return instantiate(*proto, *node);
        return node;
    }

    // --- values ---------------------------------------------------------------------------
    Value parseValue(int depth) {
        enter(depth);
        Value v = parseValueText(depth);
        v.end = consumedEnd_;
        return v;
    }

    Value parseValueText(int depth) {
        Value v;
        v.line = cur_.line;
        v.column = cur_.column;
        v.begin = cur_.begin;
        switch (cur_.kind) {
        case TokenKind::LBracket:
            advance();
            while (cur_.kind != TokenKind::RBracket) {
                if (cur_.kind == TokenKind::End) expected("']'");
                element(v, depth + 1, true);
            }
            advance();
            return v;
        case TokenKind::Number:
        case TokenKind::String:
            while (cur_.kind == TokenKind::Number || cur_.kind == TokenKind::String)
                element(v, depth, false);
            return v;
        case TokenKind::LParen:
            element(v, depth, false);
            return v;
        case TokenKind::Identifier:
            if (version_ == Version::V2 && isWord("IS")) {
                advance();
                v.isRef = identifier("an interface field name after IS");
                if (protoDepth_ == 0) warn(v.line, v.column, "IS outside a PROTO body ignored");
                return v;
            }
            element(v, depth, false);
            return v;
        default:
            expected("a field value");
        }
    }

    // One element of a value; `inList`: inside [ ], where statements may appear too.
    void element(Value& v, int depth, bool inList) {
        switch (cur_.kind) {
        case TokenKind::Number:
            if (!cur_.valid) fail(cur_, "expected a number, got " + describe(cur_));
            if (v.numbers.size() < limits_.maxNumbersPerValue) v.numbers.push_back(cur_.number);
            if (next_.kind == TokenKind::Number && next_.valid)
                numberRun(v.numbers);
            else
                advance();
            return;
        case TokenKind::String:
            v.strings.emplace_back(cur_.text);
            advance();
            return;
        case TokenKind::LParen: // VRML 1.0 bit mask ( A | B | C )
            advance();
            for (;;) {
                v.words.push_back(identifier("a bit mask name"));
                if (cur_.kind == TokenKind::RParen) break;
                expect(TokenKind::Pipe, "'|' or ')'");
            }
            advance();
            return;
        case TokenKind::Identifier: {
            if (inList && version_ == Version::V2 && statement()) return;
            bool isNode =
                isWord("DEF") || isWord("USE") || isWord("NULL") || next_.kind == TokenKind::LBrace;
            if (isNode) {
                NodePtr node = parseNode(depth + 1);
                if (node) v.nodes.push_back(std::move(node));
            } else {
                v.words.emplace_back(cur_.text);
                advance();
            }
            return;
        }
        default:
            expected(inList ? "a value or ']'" : "a field value");
        }
    }

    // --- PROTO expansion --------------------------------------------------------------------
    struct Expansion {
        const Proto& proto;
        const Node& instance;
        std::unordered_map<const Node*, NodePtr> copies;
    };

    NodePtr instantiate(const Proto& proto, const Node& instance) {
        if (proto.external || proto.body.empty()) {
            auto empty = std::make_shared<Node>();
            empty->type = ""; // draws nothing
            empty->line = instance.line;
            empty->column = instance.column;
            return empty;
        }
        Expansion e{proto, instance, {}};
        return copyNode(e, proto.body[0]);
    }

    NodePtr copyNode(Expansion& e, const NodePtr& source) {
        if (!source) return nullptr;
        auto it = e.copies.find(source.get());
        if (it != e.copies.end()) return it->second;
        if (++expanded_ > limits_.maxExpandedNodes)
            throw LoadError(name_, SourcePlace{e.instance.line, e.instance.column, std::nullopt},
                            "PROTO expansion creates more than " +
                                std::to_string(limits_.maxExpandedNodes) + " nodes");
        auto copy = std::make_shared<Node>();
        copy->type = source->type;
        copy->defName = source->defName;
        copy->line = source->line;
        copy->column = source->column;
        e.copies[source.get()] = copy;
        for (const Field& f : source->fields) {
            if (!f.value.isRef.empty()) {
                const Value* given = e.instance.find(f.value.isRef);
                const InterfaceField* decl = e.proto.find(f.value.isRef);
                if (given)
                    copy->fields.push_back({f.name, *given});
                else if (decl && (decl->kind == "field" || decl->kind == "exposedField"))
                    copy->fields.push_back({f.name, decl->defaultValue});
                // eventIn/eventOut IS, or an undeclared name: no value
                continue;
            }
            Field c{f.name, f.value};
            for (NodePtr& n : c.value.nodes) n = copyNode(e, n);
            copy->fields.push_back(std::move(c));
        }
        for (const NodePtr& child : source->children) copy->children.push_back(copyNode(e, child));
        return copy;
    }

    Tokenizer tokenizer_;
    const std::string& name_;
    std::vector<std::string>& warnings_;
    ParseLimits limits_;
    Version version_;
    Token cur_, next_;
    std::string held_;
    std::size_t consumedEnd_ = 0; // end offset of the last token consumed by advance()
    std::vector<std::map<std::string, std::shared_ptr<Proto>>> protoScopes_;
    std::vector<std::map<std::string, NodePtr>> defScopes_;
    int protoDepth_ = 0;
    std::size_t expanded_ = 0;
};

} // namespace

std::string formatWarning(const std::string& name, std::uint32_t line, std::uint32_t column,
                          const std::string& message) {
    return formatSourceMessage(name, SourcePlace{line, column, std::nullopt}, "warning", message);
}

Parsed parse(std::string_view data, const std::string& name, std::vector<std::string>& warnings,
             const ParseLimits& limits) {
    Header header;
    if (!parseHeader(data, header))
        throw LoadError(
            name, SourcePlace{1, 1, std::nullopt},
            "expected '#VRML V1.0 ascii', '#VRML V2.0 utf8' or '#Inventor V2.1 "
            "ascii' header, got '" +
                std::string(data.substr(0, std::min<std::size_t>(data.find_first_of("\r\n"), 24))) +
                "'");
    Parsed parsed;
    parsed.version = header.version;
    Parser parser(data, name, warnings, limits, header.version);
    parsed.roots = parser.parseFile();
    return parsed;
}

} // namespace facet::vrml
