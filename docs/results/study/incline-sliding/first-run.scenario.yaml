name: incline_tilting
seed: 1
time:
  duration_s: 6.3000000000000007
  time_step_s: 2.5000000000000002e-06
  rayleigh_fraction: 0.10000000000000001
  force_time_step: false
gravity_m_s2: [0, 0, -9.8100000000000005]
materials:
  - name: steel
    density_kg_m3: 7850
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 79000000000
  - name: glume
    density_kg_m3: 1097.5625983049611
    poisson_ratio: 0.29999999999999999
    shear_modulus_pa: 10000000
interactions:
  - materials: [glume, steel]
    restitution: 0.48682350717160472
    static_friction: 0.5
    rolling_friction: 0.048000000000000001
  - materials: [glume, glume]
    restitution: 0.23200000000000001
    static_friction: 0.96599999999999997
    rolling_friction: 0.058999999999999997
  - materials: [steel, steel]
    restitution: 0.5
    static_friction: 0.29999999999999999
    rolling_friction: 0
contact:
  rolling_model: standard
  rolling_damping_ratio: 0.29999999999999999
  member_damping: shared
neighbour:
  skin_m: 0
  prune_fraction: 0.25
walls:
  - name: plate
    type: mesh
    material: steel
    primitive:
      shape: plate
      centre_m: [0.0060307379214091517, 0, 0.034202014332566873]
      normal: [0.34202014332566871, 0, 0.93969262078590843]
      length_direction: [0.93969262078590843, 0, -0.34202014332566871]
      length_m: 0.20000000000000001
      width_m: 0.20000000000000001
    motion:
      - type: rotation
        axis_point_m: [0.10000000000000001, 0, 0]
        axis: [0, 1, 0]
        angular_velocity_rad_s: 0.087266462599716474
        start_s: 0.29999999999999999
        stop_s: 6.3000000000000007
    surface_velocity_m_s: [0, 0, 0]
particles:
  - name: specimens
    material: glume
    fill: list
    velocity_m_s: [0, 0, 0]
    angular_velocity_rad_s: [0, 0, 0]
    spheres:
      - position_m: [0.0043956018160073961, -0.00012850030080280761, 0.037102621022742609]
        radius_m: 0.00088234675035599164
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0050699210842327438, -9.1992029748267092e-05, 0.036854839667373442]
        radius_m: 0.001113814216932513
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057442403524580691, -5.5483758693741984e-05, 0.036607058312004274]
        radius_m: 0.0012446500464335711
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0064185596206833952, -1.8975487639218454e-05, 0.036359276956635114]
        radius_m: 0.001305343961602092
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0070928788889087413, 1.7532783415324282e-05, 0.03611149560126594]
        radius_m: 0.001305343961602091
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077671981571340674, 5.4041054469847632e-05, 0.03586371424589678]
        radius_m: 0.0012446500464335713
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0084415174253593926, 9.0549325524372557e-05, 0.035615932890527613]
        radius_m: 0.0011138142169325126
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0091158366935847369, 0.00012705759657891596, 0.035368151535158446]
        radius_m: 0.00088234675035599088
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0068180294303828359, 0.0019021458850721482, 0.036278740752996239]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0021778067238950203, -2.3665116431339394e-05, 0.037898553197775797]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011296811986952787, 0.00047635265260037823, 0.034544778977030809]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0041430501399335132, 0.00011353987649409299, 0.035392813888888881]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0082199875108843294, 0.00033382554690263391, 0.033902915123124683]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0052361544856378353, 0.00011002466886240634, 0.038580992164442551]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00942044335325724, 0.00033818221278467011, 0.0370409129971985]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0038993690371492739, 0.0013412746301465805, 0.037391629730749915]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0096221341564038942, 0.0016096561765391749, 0.035112552914669658]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0073399081959972775, 0.00058835667467718191, 0.037944718961018087]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0060829882935050554, 0.00063326164058841031, 0.034575235720629462]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0079431552690536721, 0.0015954463171914712, 0.0347923189046421]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0055868932305961046, 0.0015948216061546529, 0.037429503399551735]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0082788325767035997, 0.0016689083062403089, 0.036602545658774112]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0049972058670781604, 0.0015202542050379985, 0.035973897024789085]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0028529554353761474, 0.00015864693067346638, 0.036398515645910602]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0035933896916324152, 0.00011000033975620187, 0.038640456206579195]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010698750136463771, 0.00041488794875633474, 0.036051935300133044]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0098306792085890281, 0.00041431453198481367, 0.033818113976512257]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0096838826890424182, 0.0012553060402377774, 0.036328501912289791]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0046897978213122238, 0.0010689932902922317, 0.038159187844120562]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0038725094039820849, 0.0010842118544186401, 0.036187381672942005]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.008871364642567197, 0.0012655473514051297, 0.034280812300268033]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.002896276437200359, 0.00085382851190211775, 0.037652974547296832]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010599694678542665, 0.0012302470339338473, 0.035180298511506607]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.007180488856741417, 0.0015237133446741097, 0.037291916750606766]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0061407290170428395, 0.00059392284830650998, 0.038287914874788838]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0072267078289395973, 0.00089560964065499835, 0.034309447391977783]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0064868665168071136, 0.0015866872040815638, 0.035212832732104703]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0084718751998493977, 0.00077128645854730022, 0.037410834230475934]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0051147192047188567, 0.00085255204719304311, 0.035122319043944486]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0083633471451496719, 0.0018555434247844145, 0.035767359730114599]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0047305797074839919, 0.0015920852670145292, 0.037149216540122099]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0075696289819565292, 0.0019073707264248318, 0.035878752739305797]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057366860033188447, 0.0018087640024826936, 0.03647197707074825]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010003040348307329, 0.0011063558817056764, 0.034213855521665407]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0055528926276429092, 0.0014278741669133642, 0.035436082496802669]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.006387216352896445, 0.0014353512581649977, 0.037607947436369554]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0032164745115212563, 0.0010077601568481186, 0.03689085806336876]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023906894208166685, 0.00037225996893072889, 0.037240322546106507]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0090471009621491145, 0.0011304931782913118, 0.036882733865903315]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0028189594865028495, -1.931520770800119e-06, 0.038481217201346812]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010672622229560245, 0.00045156398430010831, 0.033998191353750498]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0034673571641400335, 7.896939607020625e-05, 0.035844066767129604]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011201658520657699, 0.00045048266845579835, 0.035381539936659073]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0038191731977801151, 0.0010172846801954467, 0.038083673802925523]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.009025223576782964, 0.0005889161250282719, 0.033862525214478405]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0044563581217806087, 7.5349773044150611e-05, 0.038665833314276754]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0067275915967344333, 0.00025743505931367521, 0.03425477845721521]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010079524215976573, 0.00037691777977138439, 0.036592577050369279]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.005464887024328827, 0.00086681302206516103, 0.038274260297874098]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0044718979773292339, 0.00095007954996455994, 0.035570915918861745]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0055371482471828631, 0.00019371285043488982, 0.03468852933800233]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010364990835097652, 0.0011164659004189558, 0.035874337985695462]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0080553573213869457, 0.0010949294979921084, 0.034237499004977155]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0090258320994708249, 0.0016099171697956502, 0.036244206277480574]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0067882933629144493, 0.00019580804441445324, 0.038215271609226366]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0061210868195062992, 0.0017751040001715355, 0.035827431853379763]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0064568586808212, 0.0017965011804994327, 0.036897533173332706]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087775507242269946, 0.0016975479316610825, 0.034968195950784653]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0047624298145624794, 0.001473126835219185, 0.037568548810994307]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0042282888082668035, 0.0014502098083431297, 0.03665494105218077]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0079188774798059081, 0.0013494390416744419, 0.037234461591528829]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0075408705236643687, 0.0017766251948005708, 0.036696800040476672]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0048214635754298745, 0.00015238996930110407, 0.035019352845231846]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0079795121509492091, 0.0002559674651831971, 0.037778811976000352]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0074051842072325978, 0.00030479021405714548, 0.034069664769164218]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0072560680217721241, 0.0017415737228326073, 0.035225107524527337]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0060057082425975976, 0.00020137842656936885, 0.038422557658877164]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087126771192372297, 0.00029758254614487597, 0.037436649536710331]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0065941656045055853, 0.0010092158346787792, 0.03457627047376334]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0071103411371139322, 0.0014397965308766824, 0.034784310046943691]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077644157212223164, 0.00099393205039939136, 0.037592114364372466]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0095480175173784966, 0.0010919470719732559, 0.034130746589207145]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0032489802897438217, 0.0005741590800029579, 0.038357202591891841]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0040863158858404722, 0.00077274595914203839, 0.038378807352366026]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0069888778051293088, 0.00094290758521570987, 0.03789182313310005]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0034125303677900627, 0.00077465408318351222, 0.036252764980515349]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010908553177510754, 0.00091175704086176364, 0.034488224664375337]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0024868139268981295, 0.00035651852711008838, 0.038063523632952644]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0038786277982745306, 0.00049380099764921408, 0.035676971456101415]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0048486603678826266, 0.00050909100731814135, 0.038524366304623393]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0055097452658507632, 0.00092131406664748713, 0.034968205330498575]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0094540165533223836, 0.0015259158873223897, 0.034703207109299222]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0096266069193766401, 0.0015484659238279735, 0.035825694849414995]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0051185489625663544, 0.0013472833526300633, 0.035584616185179108]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010051409494968282, 0.0014867081294676976, 0.035170505898858943]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057602961424997635, 0.0012532492089514825, 0.037917857061711135]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0040739013310015504, 0.0012587629656596777, 0.037781333321765809]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0095570382479147498, 0.0006981413213724484, 0.036848342366507983]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0068303609201081587, 0.0018772319971418442, 0.035842264812759136]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0046061156508448884, 0.0014413765507061463, 0.03614232058345581]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0083678846901241825, 0.001651750873456368, 0.03484363705046533]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0080115237777098319, 0.00186810769149639, 0.035543423250914669]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.005970468432234124, 0.0016839459136907798, 0.037232966398022073]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003443445502604225, 0.0011790977234730283, 0.03732570318904524]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.006202506474653968, 0.001335083304173965, 0.035002438504997187]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0083195476289778577, 0.0018053297022606212, 0.036194307526256242]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0071361517429684423, 0.0012464567150319036, 0.037618326940475122]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087105652295661681, 0.00089012547713805679, 0.034015651519736248]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0053102917218467247, 0.0016958091992635869, 0.036221483714299944]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0053682736408680225, 0.0017035009546924281, 0.037069866539327506]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0026671589122710324, 0.00070254640986808215, 0.037313973831192837]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025742249776161399, 1.6282718470671199e-05, 0.036669215628664625]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0043315224581482632, 0.0014345270026919054, 0.037473627647535028]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057102696188688863, 0.0017513936383874997, 0.036056823175569824]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010145595287935221, 0.00074959606619505914, 0.03640379474030607]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0038501499304298683, 0.0012648355385390245, 0.036574324991422318]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0046371403650050918, 0.00068447505737517409, 0.0352887348553277]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0086322912361803568, 0.0013520291369431637, 0.036895073290199636]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0091346588551583056, 0.0017066209169755199, 0.035826590216716553]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010742681162946993, 0.00077505486192165206, 0.035816849495628703]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010447826422062753, 0.0010967668955059128, 0.034375303961480919]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0021656974851511183, -1.3736275013726234e-05, 0.037422387588514058]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.007902938755435799, 0.0016553027332795779, 0.036813996827728263]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0088484981291112735, 0.00065460976810156034, 0.037273954405866352]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0079049160065120996, 0.00072498466507971344, 0.034065909739123289]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0098664465841064083, 0.0014808042473595357, 0.034798240393183841]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0059256957439078693, 0.00021336593950729068, 0.034531608478292522]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057218789833209851, 0.00054098887563205716, 0.038394320134412456]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010264587692239563, 0.00082334479800814648, 0.034043178865246271]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0071874271133660168, 0.0019128016191596348, 0.03607204977341337]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0084926297976583905, 0.001802173668844348, 0.035284962813125348]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0060785391679844406, 0.0015585835877439168, 0.035355499906647624]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0028641930157068895, 0.00075577398132044933, 0.036932423361329063]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0049498769488103217, 0.0012875697895622033, 0.037916437230843335]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0064483939885132411, 0.0018758736846718931, 0.036478006290880716]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077886462797024623, 0.0013364149981116155, 0.034495278662831065]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0036549243165119247, 0.00071840438551874493, 0.038354537113231287]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0064688754695500904, 0.00062159519768859397, 0.034428026734304604]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025805280663166079, 0.00061061139246697878, 0.037735948139679287]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010251266493150788, 0.00043348625622091001, 0.033876331463331903]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0068213563687438018, 0.001837788056287261, 0.036710402584803452]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0067927305259996712, 0.0014561420504736308, 0.037490455828188995]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0089224933935541911, 0.0014361371090955786, 0.036622837166004313]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0092940183517944263, 0.0013579277442926411, 0.03648542573241606]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0109376560062724, 0.0010041615671955446, 0.035066042540793541]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087100964947892916, 0.0017680036412997049, 0.036021076922234094]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0052852905402374951, 0.00052547896334496122, 0.038470414355514793]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0053933228608708727, 0.0015841500991617163, 0.035811254213835346]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0033804924154138519, 0.00089170911889010205, 0.038075513153108663]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010014770883228011, 0.0013661385399411801, 0.035837742286979626]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0063931330221451942, 0.00017229882245829679, 0.038330734059367731]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.004616812126032677, 0.0015853286859210762, 0.036714788460251654]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0094073995203473783, 0.00039371820874297482, 0.033801112509560083]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0024351138274161513, -1.6769618517366205e-05, 0.038260664704158148]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011018327175569271, 0.00056024965017514611, 0.034235081029941619]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011338157759055219, 0.00046635996921545015, 0.03498759284618963]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010977653780766847, 0.0004337255171163223, 0.035731129764187103]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0063878146171199709, 0.00090303221307319321, 0.038079085444806822]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0053190607947913703, 0.00055645806975050238, 0.034875430695022233]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0059627690847213113, 0.0014791140067908445, 0.037614463135147685]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0079389341504992016, 0.0018137716751186867, 0.036403574977434253]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0075951369026226335, 0.00023396635552930009, 0.037935081798356092]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0086189627606510031, 0.00047567119978154574, 0.03387106777001004]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.009839267479342894, 0.00081172688880387905, 0.033962381224041362]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0047218487445188327, 0.0012706923902483223, 0.035747579917061935]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0083515071863399671, 0.00027573190193169424, 0.037613040430802901]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0072048355827441721, 0.00021480688643394106, 0.038078433426807119]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0036585299814636653, 0.0011763047528489466, 0.037711826932907609]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010137158982777561, 0.0013068038092650435, 0.034547270043879967]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0091181918034352084, 0.0010079289278628694, 0.034058679132186243]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0040152907976902449, 5.1481420262394279e-05, 0.038677084007669393]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0031441335011946638, 5.371408821361608e-05, 0.036099136356532523]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0031874971930034614, 0.00019030669005077239, 0.038547322754306348]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0042554781244545509, 0.0010666202343466362, 0.038122835626689146]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003797420750306502, 9.4526595310988028e-05, 0.035611517273585871]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0051004929760870427, 0.0015963330174750461, 0.037349549327253741]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0097616866391841972, 0.00035866249880211272, 0.036820496653494177]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0022932062209385529, 0.00031578970497209136, 0.037664440635624963]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.004863192993916618, 0.0010429265071288836, 0.035405215109383256]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0040940361195309465, 0.00085852314915105569, 0.035756460007010889]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0035817295221481841, 0.0012222564279860358, 0.036925500486778021]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.005029427075507205, 0.00085808953095151109, 0.038324627877788481]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0070819296417711291, 0.0004910609703620794, 0.034193202838765202]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0053554988747275545, 0.0011873731714570044, 0.038025917355699664]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010647374272249776, 0.0010822819652367408, 0.035556987031707218]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0051699858349661138, 0.0001731100461818212, 0.034851075590467039]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0098006317142102992, 0.00091053192820923453, 0.036564756264431168]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0066148208388878173, 0.0013443551227692054, 0.034847304097806488]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010388954410756403, 0.00039902407408607201, 0.03634178958821066]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.007528415653745733, 0.0013070228456510268, 0.037429168550270557]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0084638377217417429, 0.0011802250136344113, 0.03423910428726866]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0065513830641395149, 0.00054649068139614562, 0.038202715128133696]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0063209651791530505, 0.00023649562127386295, 0.034387672265514029]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.006464143028442771, 0.0018696213569442614, 0.036041952394375569]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0091894058672454815, 0.00075146714090514174, 0.037046499493673522]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0034566891852595375, 0.00045592240385687783, 0.035977688558019028]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0048467831166386669, 9.1205650394952866e-05, 0.038632994150560172]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.004210769387947867, 0.001322421719207546, 0.036273212063724261]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0068824676510604241, 0.0015936911919817967, 0.035069633869675536]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0076433729045439977, 0.0010141362497505027, 0.034270421137121226]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011161926558001297, 0.00078954552891516644, 0.034793052550895952]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0090099481437195521, 0.0017545844686647392, 0.035335589861688062]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.008119495075856898, 0.0010134840921573345, 0.037433777221421723]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0069674124998173508, 0.0011386426843462722, 0.034542556446971739]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0063977772483919141, 0.0016510614276904847, 0.037268392618591689]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0042509900412018098, 0.00056702544705145626, 0.035463377693631143]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0090215407625461475, 0.0015359999612162773, 0.034638643390054062]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0075982482211960703, 0.001853088367532729, 0.035473999745629474]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0034833931181160608, 0.0010440359126328825, 0.036551968384825252]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0075681324026396542, 0.0015750355978345393, 0.037085552493078475]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0060891561982847888, 0.0018457677999772762, 0.036249244274477371]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0056988466410030237, 0.00058265726920980374, 0.034713883439315092]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0073969701369862688, 0.00095003935799850287, 0.037754710832131132]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0058798174784724568, 0.00095247391521640051, 0.034820002779499835]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0053244680785346967, 0.0011656771259523763, 0.035255678032287852]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0039543643091724647, 0.001387220229205165, 0.036976412189165253]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077306404207969932, 0.0006184591416724957, 0.037790607081577367]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0078094745437670343, 0.00031294095871416019, 0.033977585458192662]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.006946543626506845, 0.00056907051631351047, 0.038080485893043761]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0058871335529599375, 0.0009225142282576202, 0.038172341913627519]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057928351122053861, 0.0016369889722711885, 0.035661531866756448]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0098278669876161098, 0.0015487746648653383, 0.035487998940013567]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0045020774347935867, 0.0012958458497310203, 0.037849925997824975]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0026069720423900194, 0.00041079297820744917, 0.0368550453730557]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0092814246811087232, 0.0013323425475944329, 0.034358112420030194]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0094201126547023492, 0.00076505497075330731, 0.033916849042661727]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029710923851922364, 0.00072295819741726927, 0.038054600395686061]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0045274690028504934, 0.00077442762634517609, 0.038398685340605032]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0094035915332487084, 0.0015201566074087762, 0.036129334409220254]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003263096479639396, 0.0010344500654900627, 0.037687656201825459]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010453313102720765, 0.00077359542041603659, 0.036122207867100319]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0043419844167115612, 0.0015119819887146754, 0.037055607645786533]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0066340852523921676, 0.0011692584660751456, 0.03782768776235735]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0071872109129116121, 0.0017342273323771756, 0.036920703578181377]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.002846198489245823, 0.00039717805274314328, 0.038316058252690702]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0090745233170958263, 0.00032112832141336961, 0.037243033467017864]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0052836490435435703, 0.0014457193621159436, 0.037695970646849618]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087536251729040167, 0.0018061229245153344, 0.035623332770890963]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.009715291735701112, 0.0013352608128417731, 0.034428570435686673]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0081211177143688893, 0.00063648407992298727, 0.037624720682599054]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0056254658644539421, 0.00013054541501822219, 0.038511927327334779]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0060912275627631792, 0.001830049966384938, 0.036710143187324226]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0068400964091226016, 0.00076249123842012708, 0.034360293801231831]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0031010869789577914, 0.00074940600344889589, 0.036565761615397097]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0082298605652955173, 0.001466439735131658, 0.036958421139894802]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010675476871708649, 0.0011611314295053665, 0.034748570841389791]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0068625837543193294, 0.001770796542873687, 0.035431975030851132]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.004315395831090767, 0.00045380695688556868, 0.038569677153567773]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057858918097391191, 0.0012597241466095674, 0.035113152717314342]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0043375045415243417, 0.0011755932921060806, 0.035908841178632196]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.007212434702948866, 0.0018702236835581806, 0.035643923078293178]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087417843687715505, 0.0010134117834110373, 0.037139401770072994]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010295866557641226, 0.0013392512348554329, 0.035497274280331385]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0030497872714425073, 0.00097526891153870145, 0.037278037325957449]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0092115451346143403, 0.0016651884021409837, 0.035003490751010793]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0075505388932100553, 0.0018832170343026102, 0.036289987994699312]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0083103646704050307, 0.00075907047965582757, 0.03400595321626388]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023285915706744501, -1.1619174463757716e-06, 0.037022981795257787]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0044852086830530586, 0.00028443730542695636, 0.035224278009447919]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0068095282917676192, 0.0016850336316695529, 0.037124168213702444]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0075037723341876764, 0.00065879904664269909, 0.034131859617271817]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0049348229966816367, 0.00051221060558438779, 0.035049319920953857]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0076729772866480674, 0.0017311618651518737, 0.035097889644881725]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0064758062103833485, 0.0017706133111225373, 0.03560635481040593]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0082041970200636069, 0.0014133899108126442, 0.034503096657583852]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0071808056959722115, 0.0018688327118039113, 0.036501967766895127]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0094260535811280001, 0.0010542441729390448, 0.036713308370330502]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0073736623051675878, 0.0012416365540178669, 0.034507390455154781]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0053649588635419805, 0.0017514620541058343, 0.036640864232341162]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003881996714295718, 0.00043298222335857344, 0.038562228478185079]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0031307607856946858, 0.0004502104654372837, 0.036263188581841403]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0086425220548804992, 0.0016519359509982732, 0.036422823339034099]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0049159871109058315, 0.001626847975752818, 0.036398394426765547]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010975508778576393, 0.00081152418407290567, 0.035450240344829076]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0094052924843999602, 0.0016786090870063912, 0.035479734065122823]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0079741159401624587, 0.001885006842511818, 0.035971697239423214]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057259751341319151, 0.0017728237571066961, 0.036897722501590749]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0086151909689309979, 0.0014775891841196835, 0.03454235135682366]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0083772619919239132, 0.0011774586435576921, 0.037194158916387769]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0075178293369558289, 0.0015267316851829639, 0.034780463998517627]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010328606942477003, 0.0013562926606676556, 0.034903323193817178]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010662746619448946, 0.00080663402448711869, 0.034177265041765541]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0061832759693587818, 0.0012111399311705152, 0.037891449397545449]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0062434198729147657, 0.0010212623634858345, 0.034715252204829905]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0080927609326703637, 0.0017730739961494377, 0.035146958739502299]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010061745274191788, 0.0011082536058522685, 0.03618552616662294]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0050064535714811204, 0.0016801768299244124, 0.036835574482712186]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0037311802602815495, 0.00077017334011191972, 0.035963788430216435]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0069990893132820071, -0.0018893527577189036, 0.036212840345001336]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0021992005778599579, -0.00047166478909949571, 0.03789076647173633]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011318801700584486, 1.5875333964055215e-05, 0.034536775375808848]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0041644253147600221, -0.00033406864421460422, 0.035385033961499807]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0082413339947151106, -0.00011318216776528108, 0.033895145638404046]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0052575009422944621, -0.00033698247676260286, 0.038573222689612503]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0094419395644100377, -0.00011196087858373465, 0.037033089016189395]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0040421191940825107, -0.0016479961989523261, 0.037339672922689478]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0097606434987795518, -0.0012908095435431154, 0.035062139636877224]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0073961978129049319, -0.00059038045190908518, 0.037924231215965491]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0061436945404148499, -0.00063796227208545774, 0.034553140453720321]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0080874186817181566, -0.0014255129619345939, 0.034739811316538659]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057461827314218561, -0.0017407926476554945, 0.037371526762620143]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0084315644028176359, -0.0015293844472395628, 0.03654695582024358]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0051496643537456976, -0.0016723146623784978, 0.03591840667368093]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0028861616823693433, -0.00053671108232674334, 0.036386429560413408]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0036223055112594026, -0.00049551364332701964, 0.038629931708935583]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010720100761495958, -3.2206485063749837e-05, 0.036044164308138366]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0098522255335127852, -3.6877970724712302e-05, 0.033810271755582197]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0097903682329394115, -0.00097456282246919583, 0.036289744343931708]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0048042849218215165, -0.0013284327946445715, 0.03811751794732781]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0039888994019484821, -0.001353062003588793, 0.036145019178116009]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0089791315929326418, -0.00099115490370376498, 0.034241588338097435]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029975873110451262, -0.0012676797677443777, 0.037616100404809907]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010697725701914917, -0.0008225792802988135, 0.035144618136964519]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0073255270651032449, -0.0015134706043675749, 0.037239127159931856]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0062035724062031953, -0.00072205405886169402, 0.038265041751714107]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0073067628950107379, -0.00078078973339240339, 0.034280309730825721]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0066376166978780494, -0.001570108756342708, 0.035157964153384742]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0085395576319601124, -0.0006460228060979088, 0.037386199839804936]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0052016262306122819, -0.00096733132756553837, 0.035090687473370741]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0085320909246074834, -0.0016780488903608388, 0.035705942017174482]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0048930399683129594, -0.0018099265347027427, 0.037090085840929335]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077471051529007622, -0.0018090829158073621, 0.035814156695790675]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.005914089283584693, -0.0019061632667963426, 0.036407407557270413]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010090383295247564, -0.00072265593183676942, 0.034182065288806122]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0056931323677108297, -0.0015088270814187191, 0.03538503940575681]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0065279689899039421, -0.0015120903486561664, 0.037556717666104446]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0033297307503261635, -0.0013638909722732454, 0.036849636163598903]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0024477417042849592, -0.00082244783643404379, 0.037219557213127169]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0091455110503826931, -0.00093027097332525229, 0.036846915523034846]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0028404717720675651, -0.00045241121961885322, 0.03847338736973023]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010694185044576664, 2.6169515047075884e-08, 0.033990343130917547]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0034892600874194268, -0.00037969048240303963, 0.035836094755012503]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011223002147563674, 3.5347794452741358e-06, 0.03537377149177403]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0039325700049761547, -0.0013573100323173251, 0.03804240074044541]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0090671405474829388, -0.00028884947922448083, 0.033847268684833037]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0044780892731530368, -0.00037971310237329311, 0.038657923822020872]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0067490327157160961, -0.00019155437013487731, 0.034246974528116536]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010100969855643372, -7.216631543796847e-05, 0.036584771475875785]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0055567784798079582, -0.0010574471903818381, 0.03824081454329635]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0045717627757313169, -0.0011411470737427148, 0.035534568104792455]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0055586527628062547, -0.00025660414134931188, 0.034680702334413123]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010454399677050932, -0.00075580694926649877, 0.035841795828544319]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0081505112606489669, -0.00089764901134584563, 0.034202865803412669]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0091689527368836662, -0.0013871117347703382, 0.03619211462555319]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0068101452473751144, -0.00026178305168230473, 0.038207318173720077]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0062924676490162361, -0.0018137096678959917, 0.035765054332714409]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0066305222060057574, -0.00184011345492622, 0.036834324819387899]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0089280359751889166, -0.0014537002390882167, 0.034913423798738533]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0049141072420714506, -0.0017030862017821478, 0.037513342742171073]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0043787002880292768, -0.0016994935508332066, 0.036600195750655394]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0080438597226148295, -0.0012677613916586162, 0.037188971775334631]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077073768915381386, -0.0017101144280287262, 0.036636196678754951]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0048428351166893337, -0.00029514246241203594, 0.035011574240353026]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0080009532266294547, -0.00019302105750833339, 0.037771008062662106]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0074277474974290512, -0.00016769812950621327, 0.034061452403145613]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0074180941457791414, -0.0016513470028002982, 0.03516613483821536]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0060319941069069561, -0.00034906277143506305, 0.038412990386686614]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087341807094202199, -0.00015271506638252417, 0.037428822869953873]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0066883624011725368, -0.00096331955526665722, 0.03454198564361341]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0072435523444619402, -0.0013497231781678378, 0.034735825132598437]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.007856826403205442, -0.0009412010652757424, 0.037558479626802428]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0096359202166815122, -0.00074878627971391597, 0.034098752623149257]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0033232107273997238, -0.00098026920703413439, 0.038330184922108587]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0041756907587990558, -0.0010988155601528902, 0.038346277558917834]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0070804520814331988, -0.00097471071189852423, 0.037858492822301026]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0035016319564180761, -0.0010911847042070601, 0.036220334654428983]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010973693141795013, -0.00045231147735746297, 0.034464515656314747]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025432923834894684, -0.00082617301164546295, 0.038042967155876135]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0039379009326994917, -0.00074741271091923606, 0.035655397799479106]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0049096918308864888, -0.00076894311841630705, 0.038502152668736307]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0056011505035888053, -0.00099276446515376201, 0.034934936544705961]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0095846356172207964, -0.0012093228390233585, 0.03465566565801257]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0097604475831950602, -0.0012542349676792229, 0.035776980831650748]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.005253333275689622, -0.0014751781009704247, 0.035535558707156314]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010176349628897016, -0.0011296105195658841, 0.03512503140904373]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0058870664208334174, -0.0014013937221720239, 0.037871716453808123]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0042086425142915246, -0.0015627953242930901, 0.037732291541718539]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0096118847554380361, -0.00045037626025048018, 0.036828379870316078]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0070082686489700598, -0.0018482587174272151, 0.035777511695007619]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0047531180756482331, -0.0016369392263965953, 0.036088816076462533]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0085156646086118441, -0.0014428460709687259, 0.034789849558913635]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0081826941780915388, -0.0017162994689494076, 0.035481122320188407]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0061361777528214298, -0.0017861030780810133, 0.037172653137787927]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0035727112268034182, -0.0015278012870249284, 0.03727865431312595]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0063302335231937117, -0.0013395949483011045, 0.034955949661218129]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0084844141087584406, -0.0016470697156596781, 0.036134301034987965]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0072555199954542175, -0.0012531835147375093, 0.037574880449654006]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087828610800110979, -0.00062379143505815189, 0.033989337982113385]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0054784596486702961, -0.0018257244287435746, 0.036160275594578017]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0055383152539356063, -0.0018572687466927632, 0.037007976453584404]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0027545392915719813, -0.001127249258952289, 0.037282169974068455]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0025955854871635388, -0.00043101870281309133, 0.036661441039000625]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0044813258811909722, -0.0017024432971734845, 0.03741910366055639]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0058816404407793597, -0.0018372104647607055, 0.035994449297372791]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010201929980105828, -0.00043008496246112893, 0.036383290589199459]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0039844889644241079, -0.001548301512624141, 0.036525429581748425]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0047104841203183144, -0.00085138558869731666, 0.035262039911524427]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087537128276150289, -0.0011906091977254064, 0.036850879445120263]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0092858051710538285, -0.0014584703357335984, 0.035771577456711681]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010797753029233768, -0.00037818186251909239, 0.035796804975554861]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010532499811299114, -0.00067634283609051607, 0.0343444853681645]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.002187303852899768, -0.00046618610919536548, 0.037414523513782959]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0080564346024604647, -0.00155898905985142, 0.0367581289083279]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0089031257046331171, -0.00048932325081760795, 0.037254071594406309]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0079652284130874232, -0.00053799200325864763, 0.034043957818372952]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0099910493451459241, -0.0011284496182930469, 0.034752888697058157]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0059470450646128929, -0.00023370118094718882, 0.034523837961034108]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057817613626366914, -0.00071298277323400777, 0.038372524730784542]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010323497920739602, -0.00041026945064821639, 0.034021737295578475]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0073674794006537729, -0.001857597388902871, 0.036006516100229195]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0086549025854905006, -0.0015959123399149988, 0.035225900348523166]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0062287059083407934, -0.0015859947867516674, 0.035300843682981226]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029551158774537328, -0.0011482033182992353, 0.036899330146038967]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.005083601072147793, -0.0015126906768870828, 0.037867765630345239]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0066289625929574483, -0.0019053373031985279, 0.036412284693620157]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0079084448263015156, -0.0011722358392004079, 0.034451675557760734]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0037410447741515048, -0.0010850077951837815, 0.038323191830089157]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0065264711329241819, -0.00058449129710457285, 0.034407063627213658]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.002660243290605188, -0.0010586714981456261, 0.037706934170820439]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010272822230947012, -1.7903357480412074e-05, 0.03386848581639644]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.006996984970419967, -0.001839976417145337, 0.036646479001507651]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0069334244495150524, -0.0014900700618724766, 0.037439247427887366]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0090501563672982996, -0.0012371993801088671, 0.036576371643543638]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0094123132671784307, -0.0011192361859264559, 0.036442369904351325]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.01101242297670155, -0.0005615020263548048, 0.035038829589051114]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0088693437036609576, -0.0015667249945371135, 0.035963115678314936]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0053458075199105956, -0.00074178158395202839, 0.038448387976246133]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0055497969159556204, -0.0016925070928466399, 0.035754302315349672]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0034839087255467954, -0.0012738882140642743, 0.038037872694482694]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010129496738932663, -0.0010362872168425581, 0.035795985490402492]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0064147341949813592, -0.00028004222725176318, 0.038322871875430146]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0047784269774335357, -0.0017989797535276205, 0.036655965464926492]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0094288812139890401, -5.6120877547650023e-05, 0.033793293812492901]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0024565935989832605, -0.00046656845545536108, 0.038252846706668897]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011049063201389809, -8.3380503105285437e-05, 0.034223894031423327]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011359740652500498, 1.440170052026838e-05, 0.034979737315406226]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010998998957088224, -1.3254817548634347e-05, 0.035723360755360978]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0064786346756789291, -0.00099879232834752568, 0.038046029646817109]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0053764228457082782, -0.00064473644510674251, 0.034854552615912048]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.006109632335688178, -0.0015962873897009198, 0.037561009283288274]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0081066828064935495, -0.0016989821792886685, 0.03634251945981426]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0076164894370743018, -0.00021316806263830374, 0.037927310111389556]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0086519540518607604, -0.00021518551481905951, 0.033859059922019701]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0098988720324669488, -0.00043642691896052753, 0.033940686940877506]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0048514113120591831, -0.0014424226914583138, 0.035700422999002231]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0083728643197158691, -0.00017149882036853918, 0.03760526706996483]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0072263758465054536, -0.00023625869202868817, 0.038070593411959779]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0037871905138644477, -0.0015179211914481021, 0.037664998328788966]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010243538992157053, -0.00092085509962179729, 0.03450855088694494]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0091999267640548391, -0.00070364840940123781, 0.034028930039421826]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0040367733145847354, -0.00039837490541796614, 0.038669265010962697]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003165523280655739, -0.00039420026198709883, 0.036091351113491182]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00322575545074098, -0.00061084334917772473, 0.038533397887275035]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0043716547671446533, -0.0013661858408059329, 0.038080550786833048]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0038189191249863902, -0.00035566180156572304, 0.035603692505117301]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0052620067916036815, -0.0017858596721355719, 0.037290763105983026]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0097832165176671322, -9.2185605926936337e-05, 0.036812660418579037]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.00234602472311384, -0.00079026027200371435, 0.037645216273014669]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0049698481790120229, -0.0011904947403651195, 0.035366395796678447]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0041872052186496351, -0.0010924916598843595, 0.035722549228178344]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003713814925753661, -0.0015436882997122707, 0.036877425331484671]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0051225518906490002, -0.0010919979460011673, 0.038290733217005386]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0071239126083584292, -0.00038808662593214422, 0.034177922288581256]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0054780140639006554, -0.0013781657322088046, 0.037981325473595243]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010731716603558709, -0.00068389522192991077, 0.035526288933622203]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0051914671032912349, -0.00027672013373466721, 0.034843257048202424]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0098741333442752734, -0.00062863470645320213, 0.03653800385891752]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0067412985868803808, -0.0013041620538609805, 0.034801269962240255]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010410683050961052, -5.5986216025991125e-05, 0.036333881009945099]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0076514558984420774, -0.0012695110242764345, 0.037384385563584338]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0085652615198899516, -0.00094364796622259687, 0.034202189043696554]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0066076987475826524, -0.0006327922935152751, 0.038182217895638075]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0063424814134870455, -0.00021406676708681495, 0.034379840996662976]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0066433223742457378, -0.0018824977516625552, 0.035976736445908118]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.009251332841250199, -0.000545319503001831, 0.037023959918437668]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0035147713052350016, -0.00076035077345432351, 0.035956548395204922]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0048681942507866893, -0.0003571558792987774, 0.038625201135048422]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0043484551230339652, -0.0015607971879943036, 0.036223098554469944]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0070318482865856661, -0.0015344256927979449, 0.035015263764768677]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077327589910033542, -0.00085766008673390153, 0.034237887262292536]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011214776452949471, -0.00031716183087746838, 0.034773816762250755]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.009165417929155862, -0.001501042736202902, 0.035279003487461595]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0082118908442770089, -0.00092133672488486495, 0.037400147911944709]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0070721850117705463, -0.0010553542989258436, 0.034504422371251543]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0065584686718461261, -0.0017139098965978316, 0.037209905723552594]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0043151911056577268, -0.00077738196585876347, 0.035440010417161022]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0091549809639500466, -0.0012583150157700796, 0.034590075128688641]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077697529591717043, -0.0017383200154550687, 0.035411577125970831]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0035983296894437134, -0.00136280235113891, 0.036510134894033444]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077159545399396855, -0.0015204454329335105, 0.037031749635135745]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0062681123053515211, -0.0019016765604083045, 0.036184109578265039]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0057567092927495195, -0.00062902011648286631, 0.034692823156403693]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0074871402941112837, -0.00093817587160118985, 0.037721891578918573]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0059722621646937368, -0.00098337126886815151, 0.034786355665399268]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0054404707545164036, -0.0012634859857331674, 0.03521345651113536]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0041005536655102977, -0.0016740694240861516, 0.03692320361489184]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077877649871267119, -0.00057776230860694848, 0.037769815439788024]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0078308226443451236, -0.00013410061157742871, 0.033969815385024131]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0070030102807984596, -0.0006133738754617857, 0.038059933711653053]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0059822416093443546, -0.0010691034670924496, 0.038137725412064741]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0059522773657936607, -0.0017018240127126549, 0.035603499632366094]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0099602623511829691, -0.0012236608036533226, 0.035439810968520467]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0046385169456990222, -0.0015612764025186516, 0.037800266077077642]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0026660732347502016, -0.000826820164101885, 0.036833534298226993]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0093938172536303065, -0.0010212229101531117, 0.034317204869079805]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0094771025499027113, -0.00042834638820638969, 0.033896106417154882]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0030602608953505593, -0.0011442819655139657, 0.03802214571215462]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0046150301064825146, -0.0010591525144694137, 0.038366815705203533]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0095362526768428459, -0.0012578444485640036, 0.036081049701708355]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.003380002479274816, -0.0014136291658364197, 0.037645105897751108]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010510067926082675, -0.00041488339832048532, 0.036101550800745584]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0044984266461942073, -0.0017640087567834643, 0.03699866733087271]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0067487300598486058, -0.0012314700935263784, 0.037785960464930102]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0073516579521461702, -0.0017093887579747596, 0.036860849750786899]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0029053335017154595, -0.00084114330221403736, 0.038294534868348835]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.009096303248943614, -0.00013495604536492567, 0.037235106220120932]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0054305554351420197, -0.0016305854241465238, 0.037642501093084424]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.008915647123466543, -0.0015867104067764377, 0.035564361603588557]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0098261052342412843, -0.00098523792266202895, 0.034388237620663217]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0081779083605508281, -0.00055274488937839328, 0.037604050577804117]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0056468817750111155, -0.00031791613544484269, 0.038504132573352279]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0062694400691794862, -0.0019018229664063005, 0.036645279139614836]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0069093132587457673, -0.00068694961618698833, 0.034335100928259359]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0031897184353269267, -0.0011065879425943459, 0.036533502403459123]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0083641167924171662, -0.0013449632922378299, 0.036909555869457725]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010765864196492928, -0.00073163141645276567, 0.034715672545613425]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0070295262640779838, -0.0017250761432173127, 0.035371212926465397]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0043736617439010632, -0.00076631494866225968, 0.038548470095632517]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0059085185387011858, -0.0013081504647332091, 0.035068520238046803]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0044600232068844952, -0.0013900184049271431, 0.035864248031299159]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0073876082765412278, -0.0017980122386867484, 0.035580165111675631]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0088308549306685968, -0.00085177728629183698, 0.037106982736793165]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010406188578529905, -0.00097095567443720098, 0.035457120348543883]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0031613476852519538, -0.0013608706615946614, 0.037237432656008464]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0093570318654884275, -0.0013813878676580652, 0.034950537911492024]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0077264818798426661, -0.0018011308419058107, 0.036225949984637261]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0083719804407485325, -0.00053119937963709996, 0.033983526909897505]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0023499934458495377, -0.00044932955889270929, 0.037015192149736587]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0045210283501530488, -0.000465647235776579, 0.035211240716822224]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0069713440578555146, -0.0017034820775008051, 0.037065272091411576]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0075597138144608434, -0.0005126478975131637, 0.034111498583591637]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0049900058151928339, -0.00064334952259196372, 0.035029235017572907]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0078319043175079251, -0.001596862057980445, 0.035040044936228538]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0066447795149685253, -0.0017677853929094227, 0.035544853557151437]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0083294509081441991, -0.0012094989315837371, 0.03445750797059649]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0073574113675175645, -0.0018293921696636293, 0.036437688559250142]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0095151955619591343, -0.00081244045054090688, 0.036680863342684493]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.007486339925187737, -0.0011178979631737836, 0.034466379155399567]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0055388741154859377, -0.0018904238852183405, 0.036577564257348767]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0039402380891323478, -0.00078662584283205176, 0.038541030351341841]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0031902541985979016, -0.00079561600183764925, 0.036241534750409761]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087916849906918924, -0.0014716221758925812, 0.036368532470343093]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0050796723136861729, -0.0018008148187284758, 0.036338817885163785]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.011032388605905667, -0.00037957229002175347, 0.035429537780751051]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0095519648570246973, -0.0013927952066291624, 0.035426349687298311]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0081477754882701304, -0.0017515245106238268, 0.035908490333016012]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0059007083225133513, -0.0018861902441765642, 0.036834124822081586]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0087447559427680371, -0.0012355762868311068, 0.034495193562943581]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0084837089796606594, -0.0010516028308592646, 0.037155415381324358]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0076574620865583996, -0.001397258831822774, 0.034729641833933636]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010439419984828852, -0.00096419652198838075, 0.034862990544832696]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.01071847566176307, -0.00036036434596732267, 0.034156981329179076]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0063040668864602981, -0.0013182917182848553, 0.037847485099150861]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0063405899740626393, -0.001013535741553854, 0.034679885180351512]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0082538521887460664, -0.0016002700544296969, 0.035088326317290294]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.010152266564681439, -0.000787314559439408, 0.036152579111317397]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0051755313241879566, -0.001860409078170743, 0.036774035213450386]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
      - position_m: [0.0038179269323264636, -0.0010463521323369235, 0.035932215223670488]
        radius_m: 0.000223724957871392
        velocity_m_s: [0, 0, 0]
        angular_velocity_rad_s: [0, 0, 0]
        body: 0
plants:
  []
factories:
  []
output:
  interval_s: 6.3000000000000007
  vtk: false
  probes: []
  progress_interval_s: 5
  checkpoint_every: 0
divergence:
  max_overlap_fraction: 1
