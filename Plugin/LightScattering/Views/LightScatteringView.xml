<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <RenderViewProxy name="LightScatteringRenderView" class="vtkPVLightScatteringView"
        label="Render View (Light Scattering)"
        processes="client|renderserver|dataserver"
        base_proxygroup="views" base_proxyname="RenderView">
      <Documentation short_help="Render view with god rays">
        ParaView's render view plus single scattering of a directional light (the sun) in a
        homogeneous medium: volumetric light shafts, after Prefiltered Single Scattering
        (Klehm, Seidel, Eisemann, I3D 2014), at constant cost per pixel.
      </Documentation>

      <IntVectorProperty name="ScatteringMethod" command="SetScatteringMethod"
          number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Prefiltered" value="0"/>
          <Entry text="Ray marched (reference)" value="1"/>
          <Entry text="Min-max mipmap (Chen et al. 2011)" value="2"/>
        </EnumerationDomain>
        <Documentation>
          Prefiltered: the paper's method, constant cost per pixel. Ray marched: a per-pixel
          march with StepCount steps through a standard shadow map, the accuracy reference.
          Min-max mipmap: the paper's peer, an exact march over the prefiltered method's
          rectified shadow map that skips lit and shadowed stretches through a min-max tree
          per epipolar slice; its cost grows with the shadow edges (ShadowMapSize and
          Rectification apply; spot and point lights and light textures are ray-marched).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExtinctionMode" command="SetExtinctionMode"
          number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Relative to the scene" value="0"/>
          <Entry text="Per world unit" value="1"/>
        </EnumerationDomain>
        <Documentation>
          How the medium is stated. Relative (the default): by Optical Depth along the longest
          view ray through the visible data, so any unit (Angstrom to parsec) shows its geometry
          and its shafts. Per world unit: by Extinction, for a medium fixed in the scene.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="OpticalDepth" command="SetOpticalDepth"
          number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="5"/>
        <Documentation>Optical depth of the medium from the camera to the farthest corner of the
          visible data's bounds (Extinction Mode: relative). Default 1: the farthest surface keeps
          at least 37% of its light. 0 is vacuum. The slider spans 0 to 5; typed values up to 1e4.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Extinction" command="SetExtinction"
          number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>Extinction coefficient sigma_t of the medium, per world unit (Extinction
          Mode: per world unit). 0 is vacuum. Default 0.05. The slider spans 0 to 2; typed values
          up to 1e6.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DensityMode" command="SetDensityMode"
          number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Homogeneous" value="0"/>
          <Entry text="Height fog" value="1"/>
          <Entry text="Density volume" value="2"/>
        </EnumerationDomain>
        <Documentation>
          Homogeneous (the default): the medium is as dense everywhere. Height fog: its
          extinction falls by a factor e per Scale Height above Height Fog Base, along Height
          Fog Up, from the extinction above (or the relative mode's) at the base, as the
          atmosphere's does; the light is attenuated by the fog on its way to each point.
          Density volume: the first dataset shown as Volume (image data) is the medium, its
          extinction the coloring array times Density Scale times the extinction above (set
          its opacity to 0 to see the medium alone: its opacity also shadows the light). The
          min-max method ray-marches either, as the prefiltered method does for a spot or
          point light.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ScaleHeight" command="SetScaleHeight"
          number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
              property="DensityMode" value="1"/>
        </Hints>
        <Documentation>Height fog: the height over which the extinction falls by a factor e, in
          world units. Default 0: a quarter of the visible data's extent along Height Fog
          Up.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HeightFogBase" command="SetHeightFogBase"
          number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
              property="DensityMode" value="1"/>
        </Hints>
        <Documentation>Height fog: the height, along Height Fog Up in world units, where the
          extinction is the medium's. Default 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HeightFogUp" command="SetHeightFogUp"
          number_of_elements="3" default_values="0 1 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
              property="DensityMode" value="1"/>
        </Hints>
        <Documentation>Height fog: the direction of increasing height (normalised). Default
          +y.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DensityScale" command="SetDensityScale"
          number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1e30"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
              property="DensityMode" value="2"/>
        </Hints>
        <Documentation>Density volume: the extinction per unit of the volume's array, in units
          of the medium's extinction (1: the array's 1 is the extinction above). Default 1, in
          [0, 1e30].</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OutsideDensity" command="SetOutsideDensity"
          number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e30"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
              property="DensityMode" value="2"/>
        </Hints>
        <Documentation>Density volume: the density beyond the volume's bounds, in the same
          units. Default 0 (vacuum), in [0, 1e30].</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Albedo" command="SetAlbedo"
          number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Single-scattering albedo sigma_s / sigma_t. Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Anisotropy" command="SetAnisotropy"
          number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-0.99" max="0.99"/>
        <Documentation>Henyey-Greenstein g: 0 isotropic, above 0 brightest looking into the
          light. Default 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxDistance" command="SetMaxDistance"
          number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Scatter only this far from the eye, in world units; 0 means up to the far
          clipping plane. Default 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ScatteringScale" command="SetScatteringScale"
          number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Factor on the in-scattered light. 1 shows the physical medium on the
          scale of ParaView's surface shading (pi times the physical radiance, as surfaces are
          shown); the default 2 lets shafts read beside lit surfaces. The scattering-only output
          is the physical radiance times this factor. The slider spans 0 to 100; typed values
          up to 1e6.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ImageSampleDistance" command="SetImageSampleDistance"
          number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="8"/>
        <Documentation>Pixels between the rays that evaluate the in-scattered light, along each
          axis, as vtkGPUVolumeRayCastMapper's ImageSampleDistance. 1 (the default): every
          pixel. N: one ray per N x N block, blended for the pixels between with the depth
          buffer's help; a pixel at a silhouette evaluates its own ray. Surfaces, their
          attenuation and silhouettes stay sharp, the shafts' edges soften over the block, and
          the scattering costs about 1/N^2 as much (needs OpenGL 4.3). The prefiltered
          method's Adaptive preset, at its Balanced and Accurate levels and for the sun, uses
          at least what keeps the rays under 2^17 at Balanced and 2^18 at Accurate (4 and 3 at
          1920x1080).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScatteringOnly" command="SetScatteringOnly"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Show the in-scattered light alone. Default off.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Preset" command="SetPreset"
          number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry text="Adaptive" value="3"/>
          <Entry text="Fast" value="0"/>
          <Entry text="Balanced" value="1"/>
          <Entry text="Accurate" value="2"/>
          <Entry text="Custom" value="4"/>
        </EnumerationDomain>
        <Documentation>The quality of the prefiltered method. Adaptive (the default) chooses
          Fast, Balanced or Accurate each time the light, the camera or the data change, from
          what the view contains: the shadow edges of the rectified shadow map, weighted by
          the medium's transmittance, and the light's angle to the view (docs/performance.md,
          "Quality that follows the scene"). Fast (M 8,
          8 bit, 256x256 map), Balanced (M 16) and Accurate (M 32, the reprojection, twice the
          columns) are the benchmark's presets; one runs its own settings and of the properties
          below only the epipole disc. Adaptive takes M, the precision, the map and the
          rectification from the level it chose and the rest from the properties below.
          Custom runs the properties below as set.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TimedMethodChoice" command="SetTimedMethodChoice"
          number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>With the Adaptive preset, a spot or point light is ray-marched instead
          of prefiltered where one timed frame per view size shows the ray march faster, at
          steps within the level's error (16, 64 or 128); a sun at the Accurate level
          composites with the min-max march over the same rectified map where that times
          faster (its error is smaller than M 32's). Serial views only: parallel ranks
          keep the prefiltered method. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CoefficientsInUse" command="GetCoefficientsInUse"
          information_only="1" panel_visibility="default" number_of_elements="1" default_values="16">
        <SimpleIntInformationHelper/>
        <Documentation>M of the last frame the prefiltered method rendered: what a preset or
          the adaptive mode chose.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayMarchedInUse" command="GetRayMarchedInUse"
          information_only="1" panel_visibility="advanced" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>1 if the last frame of the prefiltered method ray-marched its first
          light: the timed choice of the Adaptive preset for a spot or point light, or a light
          it cannot scatter (a positional light in a parallel view).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinMaxInUse" command="GetMinMaxInUse"
          information_only="1" panel_visibility="advanced" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>1 if the last frame of the prefiltered method composited its first
          light with the min-max march: the timed choice of the Adaptive preset for a sun at
          the Accurate level.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShadowMapSizeInUse" command="GetShadowMapSizeInUse"
          information_only="1" panel_visibility="default" number_of_elements="2" default_values="0 0">
        <SimpleIntInformationHelper/>
        <Documentation>The rectified shadow map's columns and rows in the last frame of the
          prefiltered method.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfCoefficients" command="SetNumberOfCoefficients"
          number_of_elements="1" default_values="16">
        <EnumerationDomain name="enum">
          <Entry text="8" value="8"/>
          <Entry text="16" value="16"/>
          <Entry text="32" value="32"/>
          <Entry text="64" value="64"/>
        </EnumerationDomain>
        <Documentation>M, the Fourier frequencies of the prefiltered visibility (2M values per
          texel): sharper shadows for more memory and time. Default 16.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShadowMapSize" command="SetShadowMapSize"
          number_of_elements="2" default_values="0 0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0 0" max="8192 8192"/>
        <Documentation>Prefiltered: the rectified shadow map's columns (along the view rays) and
          rows (epipolar slices); ray marched: the shadow map's size. 0 derives it from the
          screen (prefiltered) or uses 2048 (ray marched). Default 0 0.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StoragePrecision" command="SetStoragePrecision"
          number_of_elements="1" default_values="16" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="8 bit" value="8"/>
          <Entry text="16 bit" value="16"/>
          <Entry text="32 bit" value="32"/>
        </EnumerationDomain>
        <Documentation>Bits per stored filtered-basis value. Default 16.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfRegions" command="SetNumberOfRegions"
          number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="3"/>
        <Documentation>Independent prefix sums per slice: one more lookup each. Default 1.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RingingSuppression" command="SetRingingSuppression"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>The paper's ringing suppression, 1.04 V then a clamp: a bias of up to 4%
          that measured worse than Lanczos' factors on every built-in scene (docs/accuracy.md). Default off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LanczosSigma" command="SetLanczosSigma"
          number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Lanczos' sigma factors on the Fourier series: its 9% ripple (rings
          around the light) under 1.5%, for softer shadow edges. Default on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DepthOffset" command="SetDepthOffset"
          number_of_elements="1" default_values="0.375" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>The view ray's depth moved towards the light by this many 1/M of the
          depth range, so that the surface a ray ends on does not shadow the ray's last
          stretch. Default 0.375.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumPieces" command="SetMaximumPieces"
          number_of_elements="1" default_values="8" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>At most this many lookups per view ray, for rays whose transmittance
          differs from their slice's reference ray's (thick media above all); 1 is the paper's
          single lookup. Default 8.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EpipoleDiscRadius" command="SetEpipoleDiscRadius"
          number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="20"/>
        <Documentation>Degrees around the light's axis (towards the light and away from it)
          that are ray-marched, where the rectification collapses; 0 never. Costs nothing when
          the axis is off screen. Default 4.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="EpipoleDiscSteps" command="SetEpipoleDiscSteps"
          number_of_elements="1" default_values="64" panel_visibility="advanced">
        <IntRangeDomain name="range" min="8" max="1024"/>
        <Documentation>Ray-marching steps inside the epipole disc. Default 64.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Rectification" command="SetRectification"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Auto" value="0"/>
          <Entry text="Linear" value="1"/>
          <Entry text="Reprojection" value="2"/>
        </EnumerationDomain>
        <Documentation>How the shadow map is rectified: Auto uses the linear matrix where it is
          sound, the reprojection near the light axis. Default Auto.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StepCount" command="SetStepCount"
          number_of_elements="1" default_values="256" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="4096"/>
        <Documentation>Ray marched: segments per view ray. Default 256. The slider spans 1 to
          4096; typed values up to 65536.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SunEnabled" command="SetSunEnabled"
          number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>The view's directional light, the one that scatters. Default on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SunDirection" command="SetSunDirection"
          number_of_elements="3" default_values="-0.3 -0.85 -0.43">
        <Documentation>The direction the sunlight travels, in world coordinates.
          Default -0.3 -0.85 -0.43.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SunIntensity" command="SetSunIntensity"
          number_of_elements="1" default_values="0.6">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The sun's intensity; times its colour, the irradiance E. While the sun
          is on it takes the place of the light kit's key light; at 0.6 it and the kit's other
          lights shade a white surface to at most 1. Default 0.6.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SunColor" command="SetSunColor"
          number_of_elements="3" default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SunEnabled" value="1"/>
        </Hints>
        <Documentation>The sun's colour. Default white.</Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="LightTextureFileName" command="SetLightTextureFileName"
          number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="png jpg jpeg tif tiff exr hdr" file_description="Images"/>
        </Hints>
        <Documentation>A pattern (a gobo) the first scattering light projects into the medium:
          the Sun when it is on, else the first Light Inspector light (a spot, not a point
          light). Any image OpenImageIO reads; one factor per colour channel; the surfaces'
          shading does not show it. A spot's image covers its cone; the Sun's tiles the scene.
          Default none.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="LightTextureWidth" command="SetLightTextureWidth"
          number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The width of the Sun's pattern in world units. Default 0: the
          diagonal of the scene's bounds (the image spans the scene once).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="VolumeShadowMode" command="SetVolumeShadowMode"
          number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Threshold" value="0"/>
          <Entry text="Graded" value="1"/>
          <Entry text="Off" value="2"/>
        </EnumerationDomain>
        <Documentation>How volumes (Volume representation of image data) shadow the medium.
          Graded (the default): the light is attenuated by the volumes' own transmittance,
          exp(-integral of the extinction), the extinction being their scalar opacity per unit
          distance, in serial views, by the prefiltered and ray-marched methods. Threshold:
          volumes cast the binary shadow of VolumeShadowThreshold, as the min-max method and
          parallel views always do (with a warning where Graded was asked). Off: the light
          passes through volumes.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VolumeShadowThreshold" command="SetVolumeShadowThreshold"
          number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>The Threshold shadow's opacity, a fraction of the volume's transfer
          function's largest: volumes block the light where their opacity reaches it, as the
          isosurface at that opacity would. Default 0.5, in [0.001, 1].</Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Light Scattering">
        <Property name="ScatteringMethod"/>
        <Property name="ExtinctionMode"/>
        <Property name="OpticalDepth"/>
        <Property name="Extinction"/>
        <Property name="DensityMode"/>
        <Property name="ScaleHeight"/>
        <Property name="HeightFogBase"/>
        <Property name="HeightFogUp"/>
        <Property name="DensityScale"/>
        <Property name="OutsideDensity"/>
        <Property name="Albedo"/>
        <Property name="Anisotropy"/>
        <Property name="MaxDistance"/>
        <Property name="ScatteringScale"/>
        <Property name="ImageSampleDistance"/>
        <Property name="ScatteringOnly"/>
        <Property name="Preset"/>
        <Property name="NumberOfCoefficients"/>
        <Property name="ShadowMapSize"/>
        <Property name="StoragePrecision"/>
        <Property name="NumberOfRegions"/>
        <Property name="RingingSuppression"/>
        <Property name="LanczosSigma"/>
        <Property name="DepthOffset"/>
        <Property name="MaximumPieces"/>
        <Property name="EpipoleDiscRadius"/>
        <Property name="EpipoleDiscSteps"/>
        <Property name="Rectification"/>
        <Property name="StepCount"/>
        <Property name="VolumeShadowMode"/>
        <Property name="VolumeShadowThreshold"/>
      </PropertyGroup>
      <PropertyGroup label="Sun">
        <Property name="SunEnabled"/>
        <Property name="SunDirection"/>
        <Property name="SunIntensity"/>
        <Property name="SunColor"/>
      </PropertyGroup>
      <PropertyGroup label="Light Texture">
        <Property name="LightTextureFileName"/>
        <Property name="LightTextureWidth"/>
      </PropertyGroup>
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
