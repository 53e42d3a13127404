#version 120
// GLSL 1.20 vertex shader using compatibility built-ins (GLSL 1.20 section 7).
varying vec4 color;
uniform mat3x2 m;  // a 1.20 non-square matrix
void main()
{
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz);
    float d = max(dot(n, l), 0.0);
    color = gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse * d
          + vec4(m * vec3(1.0), 0.0, 0.0);
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_FogFragCoord = -(gl_ModelViewMatrix * gl_Vertex).z;
    gl_Position = ftransform();
}
