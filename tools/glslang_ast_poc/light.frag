#version 120
varying vec4 color;
uniform sampler2D tex;
void main()
{
    vec4 t = texture2D(tex, gl_TexCoord[0].st);
    for (int i = 0; i < 2; ++i)
        if (t.a < 0.5) discard;
    gl_FragColor = t * color * gl_Color;
}
