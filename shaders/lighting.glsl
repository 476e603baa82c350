// Shared lighting of the animated-model and static-model effects: the chapter's ambient light
// plus two omni (point) lights, Phong shading with Blinn's halfway vector, evaluated per pixel.

uniform vec3 ambientLightColor;
uniform vec3 light1Position;
uniform vec3 light1Color;
uniform vec3 light2Position;
uniform vec3 light2Color;

uniform vec4 diffuseColor;
uniform vec3 specularColor;
uniform float specularPower;

uniform sampler2D diffuseTexture;
uniform bool diffuseTextureEnabled;
uniform vec2 uvTile;

// The contribution of one omni light at world position `position`, seen from `eyePosition`.
vec3 OmniLight(vec3 lightPosition, vec3 lightColor, vec3 position, vec3 normal, vec3 toEye,
               vec3 albedo) {
  vec3 toLight = normalize(lightPosition - position);
  vec3 halfway = normalize(toLight + toEye);
  float diffuse = max(dot(normal, toLight), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(normal, halfway), 0.0), specularPower) : 0.0;
  return lightColor * (albedo * diffuse + specularColor * specular);
}

// The lit colour of a surface point, with the key light (light 1) scaled by `keyLight`: 1 where
// it reaches the point, less where a shadow blocks it. `uv` is the untiled texture coordinate.
vec4 ShadeSurfaceWithKey(vec3 position, vec3 normal, vec3 eyePosition, vec2 uv, float keyLight) {
  vec4 albedo = diffuseColor;
  if (diffuseTextureEnabled) albedo *= texture(diffuseTexture, uv * uvTile);
  vec3 n = normalize(normal);
  vec3 toEye = normalize(eyePosition - position);
  if (dot(n, toEye) < 0.0) n = -n;  // light both sides of thin, open meshes
  vec3 color = ambientLightColor * albedo.rgb;
  color += keyLight * OmniLight(light1Position, light1Color, position, n, toEye, albedo.rgb);
  color += OmniLight(light2Position, light2Color, position, n, toEye, albedo.rgb);
  return vec4(color, albedo.a);
}

// The lit colour of a surface point that nothing shadows.
vec4 ShadeSurface(vec3 position, vec3 normal, vec3 eyePosition, vec2 uv) {
  return ShadeSurfaceWithKey(position, normal, eyePosition, uv, 1.0);
}
