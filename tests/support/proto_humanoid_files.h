// Small humanoid files whose H-Anim 1.1 / 200x PROTOs are not called Humanoid, Joint, ...:
// the builder, `check` and `upgrade` must recognise them by their interface (hanim/node_kind.h).
// The expected joint centres below are derived by hand in the comments, and X_ITE, which runs
// the PROTO bodies, agrees with them.
#pragma once

namespace hanim::test {

// X3D XML: ProtoDeclare Humanoid1_1 / Joint1_1 / Segment1_1 / Site1_1 with the 1.1 interface,
// two instances of Humanoid1_1 and one native HAnimHumanoid: three humanoids.
//   alpha: translation 1 0 0; HumanoidRoot (0 1 0); l_hip (0.1 0.9 0) turned 90 deg about z,
//     so l_knee (0.1 0.5 0) is at c + Rz(0 -0.4 0) = (0.5 0.9 0), world (1.5 0.9 0); site
//     l_knee_pt (0.1 0.5 0.05) in l_hip's segment: (0.5 0.9 0.05), world (1.5 0.9 0.05).
//   beta: inside Transform translation 0 0 -2; HumanoidRoot (0 1 0) turned 90 deg about x, so
//     skullbase (0 1.6 0) is at (0 1 0) + Rx(0 0.6 0) = (0 1 0.6), world (0 1 -1.4).
//   gamma: native, scale 2: humanoid_root (0 0.9 0) -> (0 1.8 0), sacroiliac -> (0 1.9 0).
constexpr const char* kProtoHumanoidsXml = R"XML(<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 4.0//EN" "https://www.web3d.org/specifications/x3d-4.0.dtd">
<X3D profile='Immersive' version='4.0'>
<head><component name='HAnim' level='1'/></head>
<Scene>
<ProtoDeclare name='Humanoid1_1'>
 <ProtoInterface>
  <field accessType='inputOutput' type='SFVec3f' name='center' value='0 0 0'/>
  <field accessType='inputOutput' type='MFNode' name='humanoidBody'/>
  <field accessType='inputOutput' type='MFString' name='info'/>
  <field accessType='inputOutput' type='MFNode' name='joints'/>
  <field accessType='inputOutput' type='SFString' name='name' value=''/>
  <field accessType='inputOutput' type='SFRotation' name='rotation' value='0 0 1 0'/>
  <field accessType='inputOutput' type='SFVec3f' name='scale' value='1 1 1'/>
  <field accessType='inputOutput' type='SFRotation' name='scaleOrientation' value='0 0 1 0'/>
  <field accessType='inputOutput' type='MFNode' name='segments'/>
  <field accessType='inputOutput' type='MFNode' name='sites'/>
  <field accessType='inputOutput' type='SFVec3f' name='translation' value='0 0 0'/>
  <field accessType='inputOutput' type='SFString' name='version' value='1.1'/>
  <field accessType='inputOutput' type='MFNode' name='viewpoints'/>
 </ProtoInterface>
 <ProtoBody>
  <Transform>
   <IS>
    <connect nodeField='center' protoField='center'/>
    <connect nodeField='rotation' protoField='rotation'/>
    <connect nodeField='scale' protoField='scale'/>
    <connect nodeField='scaleOrientation' protoField='scaleOrientation'/>
    <connect nodeField='translation' protoField='translation'/>
   </IS>
   <Group><IS><connect nodeField='children' protoField='humanoidBody'/></IS></Group>
   <Group><IS><connect nodeField='children' protoField='viewpoints'/></IS></Group>
  </Transform>
 </ProtoBody>
</ProtoDeclare>
<ProtoDeclare name='Joint1_1'>
 <ProtoInterface>
  <field accessType='inputOutput' type='SFVec3f' name='center' value='0 0 0'/>
  <field accessType='inputOutput' type='MFNode' name='children'/>
  <field accessType='inputOutput' type='MFFloat' name='llimit'/>
  <field accessType='inputOutput' type='SFRotation' name='limitOrientation' value='0 0 1 0'/>
  <field accessType='inputOutput' type='SFString' name='name' value=''/>
  <field accessType='inputOutput' type='SFRotation' name='rotation' value='0 0 1 0'/>
  <field accessType='inputOutput' type='SFVec3f' name='scale' value='1 1 1'/>
  <field accessType='inputOutput' type='SFRotation' name='scaleOrientation' value='0 0 1 0'/>
  <field accessType='inputOutput' type='MFFloat' name='stiffness' value='0 0 0'/>
  <field accessType='inputOutput' type='SFVec3f' name='translation' value='0 0 0'/>
  <field accessType='inputOutput' type='MFFloat' name='ulimit'/>
 </ProtoInterface>
 <ProtoBody>
  <Transform>
   <IS>
    <connect nodeField='center' protoField='center'/>
    <connect nodeField='children' protoField='children'/>
    <connect nodeField='rotation' protoField='rotation'/>
    <connect nodeField='scale' protoField='scale'/>
    <connect nodeField='scaleOrientation' protoField='scaleOrientation'/>
    <connect nodeField='translation' protoField='translation'/>
   </IS>
  </Transform>
 </ProtoBody>
</ProtoDeclare>
<ProtoDeclare name='Segment1_1'>
 <ProtoInterface>
  <field accessType='inputOutput' type='SFVec3f' name='centerOfMass' value='0 0 0'/>
  <field accessType='inputOutput' type='MFNode' name='children'/>
  <field accessType='inputOutput' type='SFFloat' name='mass' value='0'/>
  <field accessType='inputOutput' type='MFFloat' name='momentsOfInertia' value='0 0 0 0 0 0 0 0 0'/>
  <field accessType='inputOutput' type='SFString' name='name' value=''/>
 </ProtoInterface>
 <ProtoBody>
  <Group><IS><connect nodeField='children' protoField='children'/></IS></Group>
 </ProtoBody>
</ProtoDeclare>
<ProtoDeclare name='Site1_1'>
 <ProtoInterface>
  <field accessType='inputOutput' type='MFNode' name='children'/>
  <field accessType='inputOutput' type='SFString' name='name' value=''/>
  <field accessType='inputOutput' type='SFRotation' name='rotation' value='0 0 1 0'/>
  <field accessType='inputOutput' type='SFVec3f' name='scale' value='1 1 1'/>
  <field accessType='inputOutput' type='SFRotation' name='scaleOrientation' value='0 0 1 0'/>
  <field accessType='inputOutput' type='SFVec3f' name='translation' value='0 0 0'/>
 </ProtoInterface>
 <ProtoBody>
  <Transform>
   <IS>
    <connect nodeField='children' protoField='children'/>
    <connect nodeField='rotation' protoField='rotation'/>
    <connect nodeField='scale' protoField='scale'/>
    <connect nodeField='scaleOrientation' protoField='scaleOrientation'/>
    <connect nodeField='translation' protoField='translation'/>
   </IS>
  </Transform>
 </ProtoBody>
</ProtoDeclare>
<ProtoInstance name='Humanoid1_1' DEF='alpha'>
 <fieldValue name='name' value='alpha'/>
 <fieldValue name='translation' value='1 0 0'/>
 <fieldValue name='humanoidBody'>
  <ProtoInstance name='Joint1_1' DEF='alpha_root'>
   <fieldValue name='name' value='HumanoidRoot'/>
   <fieldValue name='center' value='0 1 0'/>
   <fieldValue name='children'>
    <ProtoInstance name='Joint1_1' DEF='alpha_l_hip'>
     <fieldValue name='name' value='l_hip'/>
     <fieldValue name='center' value='0.1 0.9 0'/>
     <fieldValue name='rotation' value='0 0 1 1.5707963267948966'/>
     <fieldValue name='llimit' value='-1 -1 -1'/>
     <fieldValue name='ulimit' value='1 1 1'/>
     <fieldValue name='children'>
      <ProtoInstance name='Segment1_1' DEF='alpha_l_thigh'>
       <fieldValue name='name' value='l_thigh'/>
       <fieldValue name='mass' value='7'/>
       <fieldValue name='children'>
        <ProtoInstance name='Site1_1' DEF='alpha_l_knee_pt'>
         <fieldValue name='name' value='l_knee_pt'/>
         <fieldValue name='translation' value='0.1 0.5 0.05'/>
        </ProtoInstance>
       </fieldValue>
      </ProtoInstance>
      <ProtoInstance name='Joint1_1' DEF='alpha_l_knee'>
       <fieldValue name='name' value='l_knee'/>
       <fieldValue name='center' value='0.1 0.5 0'/>
      </ProtoInstance>
     </fieldValue>
    </ProtoInstance>
   </fieldValue>
  </ProtoInstance>
 </fieldValue>
 <fieldValue name='joints'>
  <ProtoInstance name='Joint1_1' USE='alpha_root'/>
  <ProtoInstance name='Joint1_1' USE='alpha_l_hip'/>
  <ProtoInstance name='Joint1_1' USE='alpha_l_knee'/>
 </fieldValue>
 <fieldValue name='segments'><ProtoInstance name='Segment1_1' USE='alpha_l_thigh'/></fieldValue>
 <fieldValue name='sites'><ProtoInstance name='Site1_1' USE='alpha_l_knee_pt'/></fieldValue>
</ProtoInstance>
<Transform translation='0 0 -2'>
 <ProtoInstance name='Humanoid1_1' DEF='beta'>
  <fieldValue name='name' value='beta'/>
  <fieldValue name='humanoidBody'>
   <ProtoInstance name='Joint1_1' DEF='beta_root'>
    <fieldValue name='name' value='HumanoidRoot'/>
    <fieldValue name='center' value='0 1 0'/>
    <fieldValue name='rotation' value='1 0 0 1.5707963267948966'/>
    <fieldValue name='children'>
     <ProtoInstance name='Joint1_1' DEF='beta_skullbase'>
      <fieldValue name='name' value='skullbase'/>
      <fieldValue name='center' value='0 1.6 0'/>
     </ProtoInstance>
    </fieldValue>
   </ProtoInstance>
  </fieldValue>
  <fieldValue name='joints'>
   <ProtoInstance name='Joint1_1' USE='beta_root'/>
   <ProtoInstance name='Joint1_1' USE='beta_skullbase'/>
  </fieldValue>
 </ProtoInstance>
</Transform>
<HAnimHumanoid DEF='gamma' name='gamma' scale='2 2 2'>
 <HAnimJoint DEF='gamma_root' containerField='skeleton' name='humanoid_root' center='0 0.9 0'>
  <HAnimJoint DEF='gamma_sacroiliac' name='sacroiliac' center='0 0.95 0'/>
 </HAnimJoint>
 <HAnimJoint USE='gamma_root' containerField='joints'/>
 <HAnimJoint USE='gamma_sacroiliac' containerField='joints'/>
</HAnimHumanoid>
</Scene>
</X3D>
)XML";

// VRML97: PROTO MyHumanoid / MyJoint / MySegment / MySite / MyDisplacer with the 1.1 / 200x
// interface and an EXTERNPROTO ExtJoint (not resolved); Wheel (name, center, children,
// rotation, translation, scale) is not a joint and Camera (a site's fields plus fieldOfView) is
// not a site.
//   The humanoid: translation 0 0.5 0, rotation 90 deg about y: Ry(x y z) = (z y -x).
//   HumanoidRoot (0 1 0) -> world (0 1.5 0); vl5 (0 1.2 0) -> (0 1.7 0); vl5 turns 90 deg about
//   z, so skullbase (0 1.6 0) is at (0 1.2 0) + Rz(0 0.4 0) = (-0.4 1.2 0), world (0 1.7 0.4);
//   site navel_pt (0 0.9 0.1) on the root's segment -> world (0.1 1.4 0).
constexpr const char* kProtoHumanoidWrl = R"WRL(#VRML V2.0 utf8
# H-Anim 1.1 / 200x PROTOs under other names; Wheel and Camera are not H-Anim.
PROTO MyHumanoid [
  field SFVec3f bboxCenter 0 0 0
  field SFVec3f bboxSize -1 -1 -1
  exposedField SFVec3f center 0 0 0
  exposedField MFNode humanoidBody []
  exposedField MFString info []
  exposedField MFNode joints []
  exposedField SFString name ""
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField MFNode segments []
  exposedField MFNode sites []
  exposedField SFVec3f translation 0 0 0
  exposedField SFString version "1.1"
  exposedField MFNode viewpoints []
] {
  Transform {
    bboxCenter IS bboxCenter bboxSize IS bboxSize center IS center rotation IS rotation
    scale IS scale scaleOrientation IS scaleOrientation translation IS translation
    children [ Group { children IS viewpoints } Group { children IS humanoidBody } ]
  }
}
PROTO MyJoint [
  exposedField SFVec3f center 0 0 0
  exposedField MFNode children []
  exposedField MFNode displacers []
  exposedField SFRotation limitOrientation 0 0 1 0
  exposedField MFFloat llimit []
  exposedField SFString name ""
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField MFInt32 skinCoordIndex []
  exposedField MFFloat skinCoordWeight []
  exposedField MFFloat stiffness [0 0 0]
  exposedField SFVec3f translation 0 0 0
  exposedField MFFloat ulimit []
] {
  Transform {
    center IS center children IS children rotation IS rotation scale IS scale
    scaleOrientation IS scaleOrientation translation IS translation
  }
}
PROTO MySegment [
  exposedField SFVec3f centerOfMass 0 0 0
  exposedField MFNode children []
  exposedField SFNode coord NULL
  exposedField MFNode displacers []
  exposedField SFFloat mass 0
  exposedField MFFloat momentsOfInertia [0 0 0 0 0 0 0 0 0]
  exposedField SFString name ""
] { Group { children IS children } }
PROTO MySite [
  exposedField MFNode children []
  exposedField SFString name ""
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField SFVec3f translation 0 0 0
] {
  Transform {
    children IS children rotation IS rotation scale IS scale
    scaleOrientation IS scaleOrientation translation IS translation
  }
}
PROTO MyDisplacer [
  exposedField MFInt32 coordIndex []
  exposedField MFVec3f displacements []
  exposedField SFString name ""
  exposedField SFFloat weight 0
] { WorldInfo {} }
EXTERNPROTO ExtJoint [
  exposedField SFVec3f center
  exposedField MFNode children
  exposedField SFString name
  exposedField SFRotation rotation
  exposedField SFVec3f translation
  exposedField MFFloat ulimit
] "joint_library.wrl#Joint"
PROTO Wheel [
  exposedField SFString name ""
  exposedField SFVec3f center 0 0 0
  exposedField MFNode children []
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f translation 0 0 0
  exposedField SFVec3f scale 1 1 1
] {
  Transform {
    center IS center children IS children rotation IS rotation translation IS translation
    scale IS scale
  }
}
PROTO Camera [
  exposedField SFString name ""
  exposedField MFNode children []
  exposedField SFVec3f translation 0 0 0
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField SFFloat fieldOfView 0.785398
] {
  Transform {
    children IS children translation IS translation rotation IS rotation scale IS scale
    scaleOrientation IS scaleOrientation
  }
}
DEF Robot MyHumanoid {
  name "robot"
  translation 0 0.5 0
  rotation 0 1 0 1.5707963267948966
  humanoidBody [
    DEF R MyJoint {
      name "HumanoidRoot"
      center 0 1 0
      children [
        DEF Pelvis MySegment {
          name "pelvis"
          mass 10
          centerOfMass 0 1 0
          displacers DEF Belly MyDisplacer { name "belly" coordIndex [0] displacements [0 0 0.01] }
          children [
            DEF Navel MySite { name "navel_pt" translation 0 0.9 0.1 }
            Shape { geometry Box { size 0.3 0.2 0.2 } }
          ]
        }
        DEF W Wheel {
          name "wheel"
          center 0 1 0
          rotation 0 0 1 1
          children Shape { geometry Cylinder { radius 0.1 height 0.05 } }
        }
        DEF Eye Camera { name "eye" translation 0 1.5 0.1 }
        DEF Spine ExtJoint {
          name "vl5"
          center 0 1.2 0
          rotation 0 0 1 1.5707963267948966
          children [ DEF Skull MyJoint { name "skullbase" center 0 1.6 0 } ]
        }
      ]
    }
  ]
  joints [ USE R USE Spine USE Skull ]
  segments [ USE Pelvis ]
  sites [ USE Navel ]
}
)WRL";

}  // namespace hanim::test
