#!/usr/bin/env python3
"""Generates parser/node_table_data.cpp from the X3D Unified Object Model (X3DUOM).

Every ConcreteNode of X3dUnifiedObjectModel-4.0.xml, plus the nodes and fields that exist
only in X3dUnifiedObjectModel-4.1.xml, becomes a NodeTypeInfo with all its fields (inherited ones
included; the UOM lists them in each ConcreteNode, which this script verifies).

Usage (from the project root):
  scripts/gen_node_table.py [--reference DIR] [--output FILE] [--check]

--check also prints the VRML97 cross-check: VRML97 fields (ISO/IEC 14772-1, written down below
from the spec) that the X3D table lacks, and the access types that differ.
"""

import argparse
import os
import sys
import xml.etree.ElementTree as ET

UOM_40 = "X3dUnifiedObjectModel-4.0.xml"
UOM_41 = "X3dUnifiedObjectModel-4.1.xml"

# UOM "fields" that are not fields of the node: IS is the PROTO-body IS element; DEF and USE
# are node syntax (Node::def); class, id and style are XML-only attributes for HTML pages. The
# latter five come from X3DNode: FontStyle.style and ScreenFontStyle.style are real fields that
# stand in the place of X3DNode's style attribute.
X3DNODE_ATTRIBUTES = {"DEF", "USE", "class", "id", "style"}


def is_pseudo_field(f, owner):
    if f.get("name") == "IS" and f.get("acceptableNodeTypes") == "IS":
        return True
    return (f.get("name") in X3DNODE_ATTRIBUTES
            and f.get("inheritedFrom", owner) == "X3DNode")

FIELD_TYPES = {
    "SFBool", "MFBool", "SFInt32", "MFInt32", "SFFloat", "MFFloat", "SFDouble", "MFDouble",
    "SFTime", "MFTime", "SFString", "MFString", "SFVec2f", "MFVec2f", "SFVec2d", "MFVec2d",
    "SFVec3f", "MFVec3f", "SFVec3d", "MFVec3d", "SFVec4f", "MFVec4f", "SFVec4d", "MFVec4d",
    "SFRotation", "MFRotation", "SFColor", "MFColor", "SFColorRGBA", "MFColorRGBA", "SFImage",
    "MFImage", "SFMatrix3f", "MFMatrix3f", "SFMatrix3d", "MFMatrix3d", "SFMatrix4f",
    "MFMatrix4f", "SFMatrix4d", "MFMatrix4d", "SFNode", "MFNode",
}
# The *VertexAttribute.name field is typed xs:NMTOKEN in the UOM; in X3D it is an SFString.
TYPE_ALIASES = {"xs:NMTOKEN": "SFString"}

ACCESS = {
    "initializeOnly": "InitializeOnly",
    "inputOnly": "InputOnly",
    "outputOnly": "OutputOnly",
    "inputOutput": "InputOutput",
}

# VRML97 (ISO/IEC 14772-1:1997) node interfaces: i = eventIn, o = eventOut, x = exposedField,
# f = field. Script's user fields are not listed.
VRML97 = {
    "Anchor": "i:addChildren i:removeChildren x:children x:description x:parameter x:url "
              "f:bboxCenter f:bboxSize",
    "Appearance": "x:material x:texture x:textureTransform",
    "AudioClip": "x:description x:loop x:pitch x:startTime x:stopTime x:url o:duration_changed "
                 "o:isActive",
    "Background": "i:set_bind x:groundAngle x:groundColor x:backUrl x:bottomUrl x:frontUrl "
                  "x:leftUrl x:rightUrl x:topUrl x:skyAngle x:skyColor o:isBound",
    "Billboard": "i:addChildren i:removeChildren x:axisOfRotation x:children f:bboxCenter "
                 "f:bboxSize",
    "Box": "f:size",
    "Collision": "i:addChildren i:removeChildren x:children x:collide f:bboxCenter f:bboxSize "
                 "f:proxy o:collideTime",
    "Color": "x:color",
    "ColorInterpolator": "i:set_fraction x:key x:keyValue o:value_changed",
    "Cone": "f:bottomRadius f:height f:side f:bottom",
    "Coordinate": "x:point",
    "CoordinateInterpolator": "i:set_fraction x:key x:keyValue o:value_changed",
    "Cylinder": "f:bottom f:height f:radius f:side f:top",
    "CylinderSensor": "x:autoOffset x:diskAngle x:enabled x:maxAngle x:minAngle x:offset "
                      "o:isActive o:rotation_changed o:trackPoint_changed",
    "DirectionalLight": "x:ambientIntensity x:color x:direction x:intensity x:on",
    "ElevationGrid": "i:set_height x:color x:normal x:texCoord f:height f:ccw f:colorPerVertex "
                     "f:creaseAngle f:normalPerVertex f:solid f:xDimension f:xSpacing "
                     "f:zDimension f:zSpacing",
    "Extrusion": "i:set_crossSection i:set_orientation i:set_scale i:set_spine f:beginCap f:ccw "
                 "f:convex f:creaseAngle f:crossSection f:endCap f:orientation f:scale f:solid "
                 "f:spine",
    "Fog": "x:color x:fogType x:visibilityRange i:set_bind o:isBound",
    "FontStyle": "f:family f:horizontal f:justify f:language f:leftToRight f:size f:spacing "
                 "f:style f:topToBottom",
    "Group": "i:addChildren i:removeChildren x:children f:bboxCenter f:bboxSize",
    "ImageTexture": "x:url f:repeatS f:repeatT",
    "IndexedFaceSet": "i:set_colorIndex i:set_coordIndex i:set_normalIndex i:set_texCoordIndex "
                      "x:color x:coord x:normal x:texCoord f:ccw f:colorIndex f:colorPerVertex "
                      "f:convex f:coordIndex f:creaseAngle f:normalIndex f:normalPerVertex "
                      "f:solid f:texCoordIndex",
    "IndexedLineSet": "i:set_colorIndex i:set_coordIndex x:color x:coord f:colorIndex "
                      "f:colorPerVertex f:coordIndex",
    "Inline": "x:url f:bboxCenter f:bboxSize",
    "LOD": "x:level f:center f:range",
    "Material": "x:ambientIntensity x:diffuseColor x:emissiveColor x:shininess x:specularColor "
                "x:transparency",
    "MovieTexture": "x:loop x:speed x:startTime x:stopTime x:url f:repeatS f:repeatT "
                    "o:duration_changed o:isActive",
    "NavigationInfo": "i:set_bind x:avatarSize x:headlight x:speed x:type x:visibilityLimit "
                      "o:isBound",
    "Normal": "x:vector",
    "NormalInterpolator": "i:set_fraction x:key x:keyValue o:value_changed",
    "OrientationInterpolator": "i:set_fraction x:key x:keyValue o:value_changed",
    "PixelTexture": "x:image f:repeatS f:repeatT",
    "PlaneSensor": "x:autoOffset x:enabled x:maxPosition x:minPosition x:offset o:isActive "
                   "o:trackPoint_changed o:translation_changed",
    "PointLight": "x:ambientIntensity x:attenuation x:color x:intensity x:location x:on x:radius",
    "PointSet": "x:color x:coord",
    "PositionInterpolator": "i:set_fraction x:key x:keyValue o:value_changed",
    "ProximitySensor": "x:center x:size x:enabled o:isActive o:position_changed "
                       "o:orientation_changed o:enterTime o:exitTime",
    "ScalarInterpolator": "i:set_fraction x:key x:keyValue o:value_changed",
    "Script": "x:url f:directOutput f:mustEvaluate",
    "Shape": "x:appearance x:geometry",
    "Sound": "x:direction x:intensity x:location x:maxBack x:maxFront x:minBack x:minFront "
             "x:priority x:source f:spatialize",
    "Sphere": "f:radius",
    "SphereSensor": "x:autoOffset x:enabled x:offset o:isActive o:rotation_changed "
                    "o:trackPoint_changed",
    "SpotLight": "x:ambientIntensity x:attenuation x:beamWidth x:color x:cutOffAngle "
                 "x:direction x:intensity x:location x:on x:radius",
    "Switch": "x:choice x:whichChoice",
    "Text": "x:string x:fontStyle x:length x:maxExtent",
    "TextureCoordinate": "x:point",
    "TextureTransform": "x:center x:rotation x:scale x:translation",
    "TimeSensor": "x:cycleInterval x:enabled x:loop x:startTime x:stopTime o:cycleTime "
                  "o:fraction_changed o:isActive o:time",
    "TouchSensor": "x:enabled o:hitNormal_changed o:hitPoint_changed o:hitTexCoord_changed "
                   "o:isActive o:isOver o:touchTime",
    "Transform": "i:addChildren i:removeChildren x:center x:children x:rotation x:scale "
                 "x:scaleOrientation x:translation f:bboxCenter f:bboxSize",
    "Viewpoint": "i:set_bind x:fieldOfView x:jump x:orientation x:position x:description "
                 "o:bindTime o:isBound",
    "VisibilitySensor": "x:center x:enabled x:size o:enterTime o:exitTime o:isActive",
    "WorldInfo": "f:info f:title",
}
VRML97_ACCESS = {"i": "inputOnly", "o": "outputOnly", "x": "inputOutput", "f": "initializeOnly"}

# VRML97 field names X3D renamed (ISO/IEC 19775-1 Annex: VRML97 compatibility). The --check
# run lists every VRML97 field missing from the X3D table; each one found is either here or
# reported as VRML97-only.
VRML97_RENAMES = [
    ("Collision", "collide", "enabled"),
    ("LOD", "level", "children"),
    ("Switch", "choice", "children"),
]


class Field:
    def __init__(self, name, type_, access, default, inherited_from):
        self.name = name
        self.type = type_
        self.access = access
        self.default = default
        self.inherited_from = inherited_from
        self.new_in_41 = False


class NodeType:
    def __init__(self, name, component, level, container_field, fields, source):
        self.name = name
        self.component = component
        self.level = level
        self.container_field = container_field
        self.fields = fields
        self.source = source


def fail(message):
    sys.exit("gen_node_table.py: " + message)


def read_fields(interface, owner):
    fields = []
    for f in interface.findall("field"):
        name = f.get("name")
        if is_pseudo_field(f, owner):
            continue
        uom_type = f.get("type")
        type_ = TYPE_ALIASES.get(uom_type, uom_type)
        if type_ not in FIELD_TYPES:
            fail(f"{owner}.{name}: unknown field type {uom_type}")
        access = f.get("accessType")
        if access not in ACCESS:
            fail(f"{owner}.{name}: unknown accessType {access}")
        fields.append(Field(name, type_, access, f.get("default", ""), f.get("inheritedFrom")))
    names = [f.name for f in fields]
    if len(names) != len(set(names)):
        fail(f"{owner}: duplicate field names")
    return fields


def read_uom(path):
    root = ET.parse(path).getroot()
    abstract = {}
    for group in ("AbstractObjectTypes", "AbstractNodeTypes"):
        for a in root.find(group):
            abstract[a.get("name")] = a
    concrete = {}
    for n in root.find("ConcreteNodes").findall("ConcreteNode"):
        name = n.get("name")
        interface = n.find("InterfaceDefinition")
        info = interface.find("componentInfo")
        container = interface.find("containerField")
        if info is None or container is None:
            fail(f"{path}: {name} lacks componentInfo or containerField")
        node = NodeType(name, info.get("name"), int(info.get("level")), container.get("default"),
                        read_fields(interface, name), os.path.basename(path))
        node.bases = [e.get("baseType") for e in interface
                      if e.tag in ("Inheritance", "AdditionalInheritance")]
        concrete[name] = node
    return concrete, abstract


def inherited_names(base, abstract, seen):
    """Field names an abstract type provides, walking its whole Inheritance chain."""
    if base in seen or base not in abstract:
        return set()
    seen.add(base)
    interface = abstract[base].find("InterfaceDefinition")
    names = {f.get("name") for f in interface.findall("field") if not is_pseudo_field(f, base)}
    for e in interface:
        if e.tag in ("Inheritance", "AdditionalInheritance"):
            names |= inherited_names(e.get("baseType"), abstract, seen)
    return names


def verify_inheritance(concrete, abstract):
    """The UOM lists inherited fields in each ConcreteNode; make sure none is left out."""
    problems = []
    for node in concrete.values():
        have = {f.name for f in node.fields}
        want = set()
        for base in node.bases:
            want |= inherited_names(base, abstract, set())
        # X3DFontStyleNode declares its own class/id, which FontStyle leaves out; not fields.
        want -= X3DNODE_ATTRIBUTES
        for missing in sorted(want - have):
            problems.append(f"{node.name}: inherited field {missing} not listed")
    return problems


def cpp_string(text):
    out = []
    for ch in text:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ch == "\n":
            out.append("\\n")
        elif ord(ch) < 0x20 or ord(ch) > 0x7E:
            for b in ch.encode("utf-8"):
                out.append(f"\\x{b:02x}")
            out.append('""')  # so a following hex digit is not part of the escape
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def vrml97_check(nodes):
    by_name = {n.name: n for n in nodes}
    renamed = {(n, v): x for n, v, x in VRML97_RENAMES}
    lines = []
    if len(VRML97) != 54:
        lines.append(f"VRML97 list has {len(VRML97)} node types, expected 54")
    for type_name, spec in sorted(VRML97.items()):
        node = by_name.get(type_name)
        if node is None:
            lines.append(f"{type_name}: VRML97 node type missing from X3D")
            continue
        fields = {f.name: f for f in node.fields}
        for item in spec.split():
            code, name = item.split(":")
            x3d_name = renamed.get((type_name, name), name)
            f = fields.get(x3d_name)
            if f is None:
                lines.append(f"{type_name}.{name}: missing in X3D (VRML97-only or renamed)")
                continue
            if x3d_name != name:
                lines.append(f"{type_name}.{name}: renamed to {x3d_name} (in rename table)")
            want = VRML97_ACCESS[code]
            if f.access != want:
                lines.append(f"{type_name}.{name}: VRML97 {want}, X3D {f.access}")
    return lines


def generate(nodes, inputs):
    out = []
    out.append("// GENERATED FILE, do not edit. Built-in X3D node types and their fields.")
    out.append("// Generated by scripts/gen_node_table.py from the X3D Unified Object Model files")
    out.append(f"// {inputs[0]} (all ConcreteNodes) and")
    out.append(f"// {inputs[1]} (the nodes and fields new in 4.1), found in /work/shared/reference/.")
    out.append("// Regenerate from the project root with")
    out.append("//   python3 scripts/gen_node_table.py --reference /work/shared/reference")
    out.append("// clang-format off")
    out.append('#include "parser/detail/node_table_data.h"')
    out.append("")
    out.append("namespace hanim::parser::detail {")
    out.append("namespace {")
    out.append("")
    out.append("using enum FieldType;")
    out.append("using enum AccessType;")
    out.append("")
    total = sum(len(n.fields) for n in nodes)
    out.append(f"constexpr FieldInfo kFields[{total}] = {{")
    offsets = []
    offset = 0
    for n in nodes:
        offsets.append(offset)
        out.append(f"  // {n.name} ({n.source})")
        for f in n.fields:
            out.append(f"  {{{cpp_string(f.name)}, {f.type}, {ACCESS[f.access]}, "
                       f"{cpp_string(f.default)}}},{'  // 4.1' if f.new_in_41 else ''}")
        offset += len(n.fields)
    out.append("};")
    out.append("")
    out.append(f"constexpr NodeTypeInfo kNodeTypes[{len(nodes)}] = {{")
    for n, off in zip(nodes, offsets):
        vrml = "true" if n.name in VRML97 else "false"
        out.append(f"  {{{cpp_string(n.name)}, {cpp_string(n.component)}, {n.level}, "
                   f"{cpp_string(n.container_field)}, {{kFields + {off}, {len(n.fields)}}}, "
                   f"{vrml}}},")
    out.append("};")
    out.append("")
    out.append("}  // namespace")
    out.append("")
    out.append("std::span<const NodeTypeInfo> builtinNodeTypes() { return kNodeTypes; }")
    out.append("")
    out.append("std::span<const Vrml97Rename> vrml97Renames() {")
    out.append("  static constexpr Vrml97Rename kRenames[] = {")
    for type_name, vrml, x3d in VRML97_RENAMES:
        out.append(f"    {{{cpp_string(type_name)}, {cpp_string(vrml)}, {cpp_string(x3d)}}},")
    out.append("  };")
    out.append("  return kRenames;")
    out.append("}")
    out.append("")
    out.append("}  // namespace hanim::parser::detail")
    return "\n".join(out) + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default="/work/shared/reference",
                        help="folder holding the X3DUOM files")
    parser.add_argument("--output", default=os.path.join(here, "..", "parser",
                                                         "node_table_data.cpp"))
    parser.add_argument("--check", action="store_true", help="print the VRML97 cross-check")
    args = parser.parse_args()

    c40, a40 = read_uom(os.path.join(args.reference, UOM_40))
    c41, a41 = read_uom(os.path.join(args.reference, UOM_41))
    problems = verify_inheritance(c40, a40) + verify_inheritance(c41, a41)
    if problems:
        fail("UOM does not list every inherited field:\n  " + "\n  ".join(problems))

    nodes = dict(c40)
    added_41 = []
    for name, node in c41.items():
        if name not in nodes:
            nodes[name] = node
            continue
        # Fields 4.1 adds to a 4.0 node (HAnimHumanoid.children, which holds the new HAnimPose;
        # the composed geometries' tangent, which holds the new Tangent) go in too: without them
        # the 4.1 nodes could not be placed. A 4.1 change to a 4.0 field is not taken.
        old_fields = {f.name: f for f in nodes[name].fields}
        for f in node.fields:
            g = old_fields.get(f.name)
            if g is None:
                f.new_in_41 = True
                nodes[name].fields.append(f)
                added_41.append(f"{name}.{f.name}")
            elif (g.type, g.access, g.default) != (f.type, f.access, f.default):
                print(f"note: 4.1 changes {name}.{f.name}; keeping the 4.0 definition")
    # Byte order, the order std::string_view compares in, for binary search.
    ordered = sorted(nodes.values(), key=lambda n: n.name.encode())
    for n in ordered:
        n.fields.sort(key=lambda f: f.name.encode())

    if args.check:
        print(f"{len(c40)} nodes from 4.0, {len(ordered) - len(c40)} new in 4.1: "
              + ", ".join(sorted(set(c41) - set(c40))))
        print("fields new in 4.1: " + ", ".join(added_41))
        gone = sorted(set(c40) - set(c41))
        if gone:
            print("in 4.0 but not 4.1: " + ", ".join(gone))
        for line in vrml97_check(ordered):
            print(line)

    text = generate(ordered, (UOM_40, UOM_41))
    with open(args.output, "w", encoding="utf-8") as f:
        f.write(text)
    print(f"wrote {args.output}: {len(ordered)} node types, "
          f"{sum(len(n.fields) for n in ordered)} fields")


if __name__ == "__main__":
    main()
